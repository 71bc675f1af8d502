#!/usr/bin/env bash
# Soak: a long headless run on the Simbody arm (scenario C) with the simulated operator writing
# "ACG" over and over (device.repeat), sampling the process's resident memory (VmRSS) while it
# runs; then a short run of the same scenario under valgrind's leak checker.
#   [SOAK_SETS="k=v ..."] tests/bench/chain/bench_soak.sh [build-dir] [sim-seconds] [leak-check-sim-seconds]
# Prints RSS at simulated minute 5 and at the end, the growth between them (target < 5 %), and
# valgrind's leak summary (target: no "definitely lost" / "indirectly lost" bytes).
# Simulated time is mapped from wall time assuming a constant real-time factor (the run's own).
set -euo pipefail
build=${1:-build/default}
sim=${2:-3600}
leak_sim=${3:-2}
here=$(cd "$(dirname "$0")/../.." && pwd)
scenario=$here/resources/scenarios/C-virtual-feedback-saturation.yaml
exe="$build/bin/teleop-console"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
args=(--headless --quiet --scenario "$scenario" --set device.repeat=true)
# SOAK_SETS="k=v k=v": extra --set overrides (e.g. to move the board out of reach)
for s in ${SOAK_SETS:-}; do args+=(--set "$s"); done

start=$(date +%s.%N)
"$exe" "${args[@]}" --set "duration=$sim" --out "$out/soak" >/dev/null &
pid=$!
: >"$out/rss"
while kill -0 "$pid" 2>/dev/null; do
  rss=$(awk '/^VmRSS:/ {print $2}' "/proc/$pid/status" 2>/dev/null || true)
  [ -n "$rss" ] && echo "$(date +%s.%N) $rss" >>"$out/rss"
  sleep 0.25
done
wait "$pid"
end=$(date +%s.%N)
outcome=$(sed -n 's/.*"outcome": "\([a-z_]*\)".*/\1/p' "$out/soak/metrics.json")
rows=$(($(wc -l <"$out/soak/log.csv") - 1))
echo "soak: scenario C, $sim s simulated, outcome $outcome, $rows log rows, $(wc -l <"$out/soak/events.jsonl") events" \
  "(load average $(cut -d' ' -f1 /proc/loadavg))"
awk -v t0="$start" -v t1="$end" -v sim="$sim" '
  { t = ($1 - t0) / (t1 - t0) * sim; rss[NR] = $2; ts[NR] = t }
  END {
    for (i = 1; i <= NR; i++) if (ts[i] >= 300) { a = rss[i]; at = ts[i]; break }
    b = rss[NR]; peak = 0
    for (i = 1; i <= NR; i++) if (rss[i] > peak) peak = rss[i]
    printf "  wall %.1f s (%.0fx real time), %d RSS samples\n", t1 - t0, sim / (t1 - t0), NR
    printf "  RSS at sim %.0f s: %d KiB; at the end: %d KiB; peak %d KiB\n", at, a, b, peak
    printf "  growth from minute 5 to the end: %+.2f %% (target < 5 %%)\n", (b - a) * 100.0 / a
    # minute-by-minute profile (every 10 simulated minutes)
    printf "  profile (sim min: KiB):"
    m = 0
    for (i = 1; i <= NR; i++) if (ts[i] >= m * 60) { printf " %d:%d", m, rss[i]; m += 10 }
    printf "\n"
  }' "$out/rss"

if command -v valgrind >/dev/null; then
  valgrind --leak-check=full --errors-for-leak-kinds=definite,indirect --error-exitcode=3 \
    "$exe" "${args[@]}" --set "duration=$leak_sim" --out "$out/leak" >"$out/vg.out" 2>&1 && rc=0 || rc=$?
  echo "leak check: valgrind, $leak_sim s simulated, exit $rc"
  grep -E "definitely lost|indirectly lost|possibly lost|still reachable|ERROR SUMMARY" "$out/vg.out" |
    sed 's/^==[0-9]*== /  /'
else
  echo "leak check: valgrind not installed (the asan preset's LeakSanitizer covers the non-Simbody tests)"
fi
