#!/bin/bash
# sigkill.sh EXE SCENARIO OUT PYTHON CHECKER: starts a long recording run, kills it with SIGKILL
# after ~2 s and checks the episode opens and holds consistent data up to the last flush.
set -u
exe=$1 scenario=$2 out=$3 py=$4 checker=$5
rm -rf "$out" && mkdir -p "$out"
"$exe" --headless --quiet --scenario "$scenario" --duration 80000 --out "$out/run" \
  --record "$out/killed.h5" &
pid=$!
# Wait until the run is recording (plugin loading may be slow on a loaded machine), then ~2 s.
for _ in $(seq 100); do
  [ "$(stat -c %s "$out/killed.h5" 2>/dev/null || echo 0)" -gt 100000 ] && break
  sleep 0.1
done
sleep 2
kill -9 "$pid"
wait "$pid" 2>/dev/null
echo "sigkill: killed pid $pid; file $(stat -c %s "$out/killed.h5") bytes"
exec "$py" "$checker" "$out/killed.h5" --killed
