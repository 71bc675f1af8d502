#!/usr/bin/env bash
# Real-time factor of the headless ideal-wall demo (30 s at 1 kHz, log written), N runs.
#   tests/bench/bench_headless.sh [build-dir] [runs]
set -euo pipefail
build=${1:-build/default}
runs=${2:-7}
exe="$build/bin/teleop-console"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
factors=()
for i in $(seq "$runs"); do
  "$exe" --headless --quiet --out "$out/run$i"
  factors+=("$(sed -n 's/.*"real_time_factor": \([0-9.e+-]*\).*/\1/p' "$out/run$i/metrics.json")")
done
printf '%s\n' "${factors[@]}" | sort -g | awk '{a[NR]=$1} END {
  printf "headless ideal-wall demo, %d runs: real-time factor min %.0fx, median %.0fx, max %.0fx\n",
         NR, a[1], a[int((NR+1)/2)], a[NR]}'
