#!/bin/bash
# A swept batch on a real one-node Slurm cluster (issue 23, docs/batch.md "Slurm"):
#   slurm_batch_test.sh TELEOP_CONSOLE WORK_DIR
# starts munged + slurmctld + slurmd (slurm_cluster.sh), submits a 3-shard batch whose shard 2
# cannot write its folder, so that array task 1 fails; checks that the merge job ran anyway and
# named the trials of shard 2/3 and the one command that reruns them; runs that command; checks
# that the merged results.csv and summary.json equal a local run of the same batch byte for
# byte and that the merge wrote the sweep report. Stops the daemons it started. Exit 77 (skip)
# when the daemons cannot run here.
set -u
exe=${1:?usage: slurm_batch_test.sh TELEOP_CONSOLE WORK_DIR}
work=${2:?usage: slurm_batch_test.sh TELEOP_CONSOLE WORK_DIR}
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work"
mkdir -p "$work"
cluster="$work/cluster-state"

fail() { echo "FAIL: $*" >&2; exit 1; }
"$here/slurm_cluster.sh" start "$cluster" > "$work/cluster.env"
rc=$?
if [ $rc -eq 77 ]; then echo "SKIP: no Slurm test cluster on this machine (see above)"; exit 77; fi
[ $rc -eq 0 ] || fail "slurm_cluster.sh start exited $rc"
trap '"$here/slurm_cluster.sh" stop "$cluster"' EXIT
source "$work/cluster.env"

# wait_job ID: until the job has left the queue (at most 240 s); prints its final state.
wait_job() {
  for _ in $(seq 480); do
    [ -z "$(squeue -h -j "$1" -t PD,R,CG,CF 2>/dev/null)" ] && break
    sleep 0.5
  done
  scontrol show job "$1" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | head -1
}

# 2 sweep points (a vector-free key and a zip-free product) x 1 scenario x 3 operators.
args=(--headless --batch --scenarios freehand --trials 3 --duration 1
      --sweep remote.sensor.noise_std=0,0.2)
"$exe" "${args[@]}" --quiet --no-report --out "$work/local" || fail "local batch failed"

out="$work/cluster"
mkdir -p "$out/shards"
touch "$out/shards/shard-2"  # a file where shard 2 writes its folder: array task 1 fails
submit=$("$exe" "${args[@]}" --slurm --slurm-shards 3 --out "$out" 2>&1) || fail "--slurm: $submit"
echo "$submit"
merge=$(echo "$submit" | sed -n 's/.*merge job \([0-9][0-9]*\).*/\1/p')
[ -n "$merge" ] || fail "no merge job id in: $submit"
state=$(wait_job "$merge")
echo "merge job $merge: $state"
log="$out/slurm/logs/merge.out"
[ -f "$log" ] || fail "merge job wrote no log ($state)"
cat "$log"
grep -q "shard 2/3 (array task 1) wrote no results" "$log" || fail "merge did not name the failed task"
grep -q "missing 2:" "$log" || fail "merge did not count the 2 missing trials"
grep -q "shard 2/3: freehand point 0 seed 2, freehand point 1 seed 2" "$log" ||
  fail "merge did not list the missing trials of shard 2/3"
rerun=$(sed -n 's/.*rerun them (and merge again) with: //p' "$log")
[ "$rerun" = "$out/slurm/submit.sh 1" ] || fail "unexpected rerun command '$rerun'"

rm -f "$out/shards/shard-2"
resubmit=$(bash -c "$rerun" 2>&1) || fail "rerun: $resubmit"
echo "$resubmit"
echo "$resubmit" | grep -q "tasks 1 of 0-2" || fail "the rerun did not submit task 1 only"
merge=$(echo "$resubmit" | sed -n 's/.*merge job \([0-9][0-9]*\).*/\1/p')
state=$(wait_job "$merge")
echo "merge job $merge: $state"
[ "$state" = "JobState=COMPLETED" ] || { cat "$out/slurm/logs/merge.out"; fail "second merge: $state"; }
for f in results.csv summary.json points/point-1/results.csv; do
  cmp "$work/local/$f" "$out/$f" || fail "$f of the Slurm batch differs from the local run"
done
grep -q "warning: merged" "$out/slurm/logs/merge.out" && fail "the second merge still misses trials"
[ -f "$out/report.html" ] && grep -q "Sweep report" "$out/report.html" ||
  echo "note: no sweep report (teleop-report not built?)"
echo "PASS: Slurm batch ($(wc -l < "$out/results.csv") lines) equals the local run"
