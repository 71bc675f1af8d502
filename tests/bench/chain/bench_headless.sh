#!/usr/bin/env bash
# Real-time factor of a headless run (log written), N runs; prints min / median / max.
#   tests/bench/chain/bench_headless.sh [build-dir] [runs] [scenario.yaml]
# Without a scenario: the ideal-wall demo (30 s at 1 kHz), the figure docs/benchmarks.md tracks.
set -euo pipefail
build=${1:-build/default}
runs=${2:-7}
here=$(cd "$(dirname "$0")/../.." && pwd)
scenario=${3:-$here/resources/scenarios/ideal-wall-demo.yaml}
exe="$build/bin/teleop-console"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
args=(--headless --quiet)
[ -n "$scenario" ] && args+=(--scenario "$scenario")
factors=()
cpu=()
TIMEFORMAT='%U %S'
for i in $(seq "$runs"); do
  t=$( { time "$exe" "${args[@]}" --out "$out/run$i" >/dev/null; } 2>&1 )
  sim=$(sed -n 's/.*"sim_seconds": \([0-9.e+-]*\).*/\1/p' "$out/run$i/metrics.json")
  factors+=("$(sed -n 's/.*"real_time_factor": \([0-9.e+-]*\).*/\1/p' "$out/run$i/metrics.json")")
  cpu+=("$(echo "$t $sim" | awk '{printf "%.3f", $3 / ($1 + $2)}')")
done
summary() {
  sort -g | awk -v what="$1" '{a[NR]=$1} END {
    printf "  %-44s min %6.0fx  median %6.0fx  max %6.0fx\n", what, a[1], a[int((NR+1)/2)], a[NR]}'
}
echo "$(basename "$scenario"), $runs runs (load average $(cut -d' ' -f1 /proc/loadavg)):"
printf '%s\n' "${factors[@]}" | summary "real-time factor (sim time / loop wall time)"
printf '%s\n' "${cpu[@]}" | summary "sim time / process CPU time (whole process)"
