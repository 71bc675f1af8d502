#!/usr/bin/env bash
# Issue 21 figures, as ratios measured in one run (the machine is noisy): for each build given,
# interleaved round by round,
#   tick   bench_sim BM_Tick/0 CPU time per Simbody remote tick in contact (us)
#   C      a whole-process headless run of scenario C (start-up included): simulated s per
#          wall s and per CPU s (user + sys)
#   batch  (with BATCH=1) the 80-trial A,B,C,freehand batch with --jobs 1, report included:
#          simulated s per CPU s and the size of trials/ per trial
#   tests/bench/chain/bench_speed.sh ROUNDS BUILD [BUILD...]     e.g. 3 /work/main/build/default build/default
set -euo pipefail
rounds=$1
shift
here=$(cd "$(dirname "$0")/../.." && pwd)
scn=$here/resources/scenarios/C-virtual-feedback-saturation.yaml
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
TIMEFORMAT='%R %U %S'
echo "load average $(cut -d' ' -f1-3 /proc/loadavg)"
for r in $(seq "$rounds"); do
  for b in "$@"; do
    tick=$("$b/bin/bench_sim" --benchmark_filter='BM_Tick/0$' --benchmark_min_time=1 \
      --benchmark_format=csv 2>/dev/null | awk -F, '/BM_Tick/{print $4}')
    t=$( { time "$b/bin/teleop-console" --headless --quiet --scenario "$scn" --out "$out/c" >/dev/null; } 2>&1 )
    sim=$(sed -n 's/.*"sim_seconds": \([0-9.e+-]*\).*/\1/p' "$out/c/metrics.json")
    echo "$t $sim" | awk -v b="$b" -v r="$r" -v tick="$tick" '{
      printf "round %d %-28s tick %5.2f us CPU | C: %5.0fx wall, %5.0fx CPU\n",
             r, b, tick, $4 / $1, $4 / ($2 + $3)}'
    if [ "${BATCH:-0}" = 1 ]; then
      rm -rf "$out/b"
      t=$( { time "$b/bin/teleop-console" --headless --batch --quiet --scenarios A,B,C,freehand \
               --trials 20 --jobs 1 --out "$out/b" >/dev/null; } 2>&1 )
      kb=$(du -sk "$out/b/trials" | cut -f1)
      echo "$t" | awk -v b="$b" -v kb="$kb" '{
        printf "        %-28s batch 80 x 30 s: %5.1f s wall, %5.1f s CPU, %5.0f sim s / CPU s, %6.0f kB per trial\n",
               b, $1, $2 + $3, 2400 / ($2 + $3), kb / 80}'
    fi
  done
done
