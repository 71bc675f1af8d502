#!/usr/bin/env bash
# Two processes on loopback over Cyclone DDS: teleop-remote serves the robot side, the headless
# console is the master, at 1 kHz. Checks zero loss both ways, that a plain Cyclone reader using
# the ROS 2 type names receives the rt/ topics, (mode kill) that kill -9 of the remote is
# detected by the master: link events, zero force from then on, a complete log, and (mode
# noremote) that a master without a remote fails with exit code 2 naming the topic and domain,
# and (mode restart) that after a kill -9 a new remote process can be started and the operator
# re-engages through it without a jump (the stylus profile releases the clutch at 5 s and
# presses it again at 6 s).
# (mode passivity) the normal run with tdpa passivity: the cumulative energies cross the process
# boundary both ways and both observers stay passive.
#   dds_two_process.sh BIN_DIR SCENARIO WORK_DIR [normal|kill|noremote|restart|passivity]
set -euo pipefail
source "${BASH_SOURCE[0]%/*}/logged_run.sh"  # logged_run
bin=$1 scenario=$2 work=$3 mode=${4:-normal}
extra=()
if [ "$mode" = passivity ]; then
  # The demo's coupling: K_P 500 N/m over K_h 150 N/m.
  extra=(--set passivity.mode=tdpa --set passivity.power_scale=3.33)
  mode=normal passivity=1
fi
rm -rf "$work" && mkdir -p "$work"
# A domain and namespace of our own, so parallel ctest runs never cross-talk.
domain=$(( ($$ % 200) + 20 ))
ns="t$$_$RANDOM"
sets=(--set transport.plugin=dds --set transport.dds.domain=$domain --set transport.dds.namespace=$ns
      # The CI VM is shared (2 cores, load ~8 while other jobs build): 1 kHz loops stall for tens
      # of ms, which the default 3 / 20 period thresholds would rightly treat as an outage. Stale
      # after 40 periods keeps the kill -9 detection within the issue's 50 ms.
      --set transport.supervision.stale_periods=40 --set transport.supervision.stop_misses=150
      --set transport.supervision.disconnect_ms=200 "${extra[@]}")
fail() {
  echo "FAIL: $*"
  for p in ${remote_pid:-} ${reader_pid:-}; do kill -9 "$p" 2>/dev/null || true; done
  exit 1
}

if [ "$mode" = noremote ]; then
  logged_run "$work/master.out" "$bin/teleop-console" --headless --scenario "$scenario" \
    "${sets[@]}" --duration 1 --set transport.dds.connect_timeout=1 --out "$work/master"
  [ $rc -eq 2 ] || fail "exit code $rc, expected 2"
  grep -q "no remote answered on rt/$ns/feedback (domain $domain)" "$work/master.out" ||
    fail "the error does not name the topic and domain"
  echo PASS
  exit 0
fi

"$bin/teleop-remote" --scenario "$scenario" "${sets[@]}" --out "$work/remote" --seconds 20 \
  > "$work/remote.out" 2>&1 &
remote_pid=$!
if [ "$mode" = normal ]; then
  "$bin/net_ros_reader" $domain "$ns" 6 > "$work/reader.out" 2>&1 &
  reader_pid=$!
fi
master_duration=4
[ "$mode" = kill ] && master_duration=6
device=()
if [ "$mode" = restart ]; then
  master_duration=9
  # The scenario's stylus profile as an HDF5 episode with a clutch track (released 5-6 s).
  stylus_csv="$(dirname "$scenario")/$(sed -n 's/^ *file: *//p' "$scenario" | head -1)"
  /usr/bin/python3 - "$stylus_csv" "$work/clutch.h5" <<'PY' || fail "cannot make the clutch episode"
import sys, numpy as np, h5py
d = np.loadtxt(sys.argv[1], delimiter=",", skiprows=1)
t = d[:, 0]
engaged = np.where((t >= 5.0) & (t < 6.0), 0.0, 1.0)
with h5py.File(sys.argv[2], "w") as f:
    f["/raw/t"] = t
    f["/raw/stylus"] = d[:, 1:4]
    f["/raw/stylus_q"] = d[:, 4:8]
    f["/raw/engaged"] = engaged
PY
  device=(--set "device.file=$work/clutch.h5")
fi
set +e
"$bin/teleop-console" --headless --scenario "$scenario" "${sets[@]}" "${device[@]}" \
  --duration $master_duration --out "$work/master" > "$work/master.out" 2>&1 &
master_pid=$!
if [ "$mode" = kill ] || [ "$mode" = restart ]; then
  # Kill the remote in contact: once it has applied master command 3500 (t = 3.5 s; the demo
  # touches the wall at 2.6 s). Its log is flushed every ~0.2 s.
  for _ in $(seq 300); do
    seq_now=$(tail -1 "$work/remote/remote_log.csv" 2>/dev/null | cut -d, -f3)
    [ -n "$seq_now" ] && [ "$seq_now" -ge 3500 ] 2>/dev/null && break
    sleep 0.05
  done
  kill -9 $remote_pid
  echo "killed the remote at master seq ${seq_now:-?}"
fi
if [ "$mode" = restart ]; then
  sleep 0.5  # an outage of several hundred ms: stale, controlled stop, disconnected
  "$bin/teleop-remote" --scenario "$scenario" "${sets[@]}" --out "$work/remote2" --seconds 20 \
    > "$work/remote2.out" 2>&1 &
  remote_pid=$!
  echo "started a new remote"
fi
wait $master_pid
master_rc=$?
set -e
cat "$work/master.out"
case $mode in
  normal) kill -TERM $remote_pid; wait $remote_pid || true; cat "$work/remote.out" ;;
  restart) kill -TERM $remote_pid; wait $remote_pid || true; cat "$work/remote2.out" ;;
esac
[ $master_rc -eq 0 ] || fail "master exit code $master_rc"
rows=$(($(wc -l < "$work/master/log.csv") - 1))
[ $rows -eq $((master_duration * 1000)) ] || fail "master log has $rows rows"
grep -q '"kind": "engaged"' "$work/master/events.jsonl" || fail "no engagement"

if [ "$mode" = normal ]; then
  grep -q "link       dds: .* lost 0 / 0" "$work/master.out" || fail "master saw losses"
  grep -q " 0 master commands lost" "$work/remote.out" || fail "remote saw losses"
  # Late ticks on a loaded machine may briefly raise link_stale; nothing worse may happen.
  for k in link_controlled_stop link_disconnected link_bad_packet; do
    ! grep -q "\"kind\": \"$k\"" "$work/master/events.jsonl" || fail "$k in a clean run"
  done
  echo "link_stale events: $(grep -c '"kind": "link_stale"' "$work/master/events.jsonl" || true)"
  wait $reader_pid || fail "ROS-typed reader: $(cat "$work/reader.out")"
  cat "$work/reader.out"
  [ -s "$work/remote/remote_log.csv" ] || fail "no remote log"
  if [ -n "${passivity:-}" ]; then
    /usr/bin/python3 - "$work/master/log.csv" <<'PY' || fail "passivity energies over DDS"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
e_in = float(rows[-1]["E_in"])
obs = min(float(r["E_obs"]) for r in rows)
obs_remote = min(float(r["E_obs_remote"]) for r in rows)
remote_seen = max(abs(float(r["E_obs_remote"])) + float(r["E_diss_remote"]) for r in rows)
print(f"tdpa over dds: master E_in {e_in:.4f} J, observer min {obs:.2e} J, remote observer "
      f"min {obs_remote:.2e} J, remote energies received: {remote_seen > 0}")
# The remote's books reached the master, and neither side generated more than 1% of the input.
sys.exit(0 if e_in > 0 and remote_seen > 0 and min(obs, obs_remote / 3.33) > -0.01 * e_in else 1)
PY
  fi
elif [ "$mode" = restart ]; then
  for k in link_stale link_controlled_stop link_disconnected link_restored; do
    grep -q "\"kind\": \"$k\"" "$work/master/events.jsonl" || fail "no $k event"
  done
  [ "$(grep -c '"kind": "engaged"' "$work/master/events.jsonl")" -ge 2 ] || fail "no re-engagement"
  # The new remote: it moves under the master's commands after the re-engagement at 6 s, and its
  # compliant reference never jumps (the new epoch re-aligns it on the robot's own pose).
  /usr/bin/python3 - "$work/remote2/remote_log.csv" "$work/master/log.csv" <<'PY' || fail "re-engagement"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
p = [tuple(float(r[c]) for c in ("p_c_x", "p_c_y", "p_c_z")) for r in rows]
step = max(max(abs(a - b) for a, b in zip(p[i], p[i - 1])) for i in range(1, len(p)))
late = [q for q, r in zip(p, rows) if int(r["master_seq"]) > 6500]
moved = max(max(abs(a - b) for a, b in zip(q, late[0])) for q in late) if late else 0.0
master = list(csv.DictReader(open(sys.argv[2])))
felt = [r for r in master[6500:] if any(float(r[c]) != 0.0 for c in ("f_h_x", "f_h_y", "f_h_z"))]
print(f"new remote: {len(rows)} ticks, largest p_c step {step * 1e3:.3f} mm, moved {moved * 1e3:.1f} mm "
      f"after the re-engagement; master rows with force after it: {len(felt)}")
sys.exit(0 if rows and step < 0.5e-3 and moved > 2e-3 and felt else 1)
PY
else
  for k in link_stale link_controlled_stop link_disconnected; do
    grep -q "\"kind\": \"$k\"" "$work/master/events.jsonl" || fail "no $k event"
  done
  # Zero force rendered from the stale event to the end of the run.
  stale_tick=$(grep '"kind": "link_stale"' "$work/master/events.jsonl" | tail -1 |
               sed 's/.*"tick": \([0-9]*\).*/\1/')
  /usr/bin/python3 - "$work/master/log.csv" "$stale_tick" <<'PY' || fail "force after the kill"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
k = int(sys.argv[2])
# log.csv has one row per tick: row index == tick.
bad = [i for i, r in enumerate(rows) if i >= k and any(float(r[c]) != 0.0 for c in ("f_h_x", "f_h_y", "f_h_z"))]
contact = [r for r in rows[k - 200:k] if abs(float(r["f_e_z"])) > 1.0]
print(f"stale at tick {k} of {len(rows)}; rows with force after it: {len(bad)}; "
      f"in contact in the 200 ticks before: {len(contact)}")
sys.exit(1 if bad or len(contact) < 100 else 0)
PY
  [ -s "$work/remote/remote_log.csv" ] || fail "the killed remote left no log"
fi
echo PASS
