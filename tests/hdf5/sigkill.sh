#!/bin/bash
# sigkill.sh EXE SCENARIO OUT PYTHON CHECKER: starts a long recording run, kills it with SIGKILL
# after ~2 s and checks the episode opens and holds consistent data up to the last flush.
set -u
exe=$1 scenario=$2 out=$3 py=$4 checker=$5
rm -rf "$out" && mkdir -p "$out"
"$exe" --headless --quiet --scenario "$scenario" --duration 80000 --out "$out/run" \
  --record "$out/killed.h5" &
pid=$!
sleep 2.2
kill -9 "$pid"
wait "$pid" 2>/dev/null
echo "sigkill: killed pid $pid; file $(stat -c %s "$out/killed.h5") bytes"
exec "$py" "$checker" "$out/killed.h5" --killed
