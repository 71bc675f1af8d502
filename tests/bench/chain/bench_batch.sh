#!/usr/bin/env bash
# Wall time of one batch with --jobs 1 and --jobs 2 (same trials, same machine, one after the
# other) and the speed-up; also checks that both give the same results.csv.
#   tests/bench/chain/bench_batch.sh [scenarios] [trials] [build-dir] [extra teleop-console args...]
# Default: ideal-wall-demo,freehand, 5 trials each, build/default. Example (issue 5's target):
#   tests/bench/chain/bench_batch.sh A,B,C 20
set -euo pipefail
scenarios=${1:-ideal-wall-demo,freehand}
trials=${2:-5}
build=${3:-build/default}
shift $(( $# < 3 ? $# : 3 ))
exe="$build/bin/teleop-console"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
export TELEOP_REPORT_TOOL=/nonexistent  # time the trials, not the report
wall() {  # wall seconds of one batch with --jobs $1 (then the extra arguments)
  local jobs=$1 start end
  shift
  start=$(date +%s.%N)
  "$exe" --headless --batch --quiet --scenarios "$scenarios" --trials "$trials" --jobs "$jobs" \
    --out "$out/j$jobs" "$@" >/dev/null || [ $? -eq 1 ]  # exit 1 (an error trial) still timed
  end=$(date +%s.%N)
  awk -v a="$start" -v b="$end" 'BEGIN {printf "%.2f", b - a}'
}
w1=$(wall 1 "$@")
w2=$(wall 2 "$@")
cmp -s "$out/j1/results.csv" "$out/j2/results.csv" && same=yes || same=NO
n=$(( $(wc -l < "$out/j1/results.csv") - 1 ))
echo "$scenarios x $trials trials ($n run), $(nproc) cores, load average $(cut -d' ' -f1 /proc/loadavg):"
echo "  --jobs 1  $w1 s wall"
echo "  --jobs 2  $w2 s wall"
awk -v a="$w1" -v b="$w2" 'BEGIN {printf "  speed-up  %.2fx (jobs 1 / jobs 2)\n", (b > 0 ? a / b : 0)}'
echo "  results.csv identical: $same"
