#!/usr/bin/env bash
# Two processes on loopback over Cyclone DDS: teleop-remote serves the robot side, the headless
# console is the master, at 1 kHz. Checks zero loss both ways, that a plain Cyclone reader using
# the ROS 2 type names receives the rt/ topics, (mode kill) that kill -9 of the remote is
# detected by the master: link events, zero force from then on, a complete log, and (mode
# noremote) that a master without a remote fails with exit code 2 naming the topic and domain.
#   dds_two_process.sh BIN_DIR SCENARIO WORK_DIR [normal|kill|noremote]
set -euo pipefail
bin=$1 scenario=$2 work=$3 mode=${4:-normal}
rm -rf "$work" && mkdir -p "$work"
# A domain and namespace of our own, so parallel ctest runs never cross-talk.
domain=$(( ($$ % 200) + 20 ))
ns="t$$_$RANDOM"
sets=(--set transport.plugin=dds --set transport.dds.domain=$domain --set transport.dds.namespace=$ns
      # The CI VM is shared (2 cores, load ~8 while other jobs build): 1 kHz loops stall for tens
      # of ms, which the default 3 / 20 period thresholds would rightly treat as an outage. Stale
      # after 40 periods keeps the kill -9 detection within the issue's 50 ms.
      --set transport.supervision.stale_periods=40 --set transport.supervision.stop_misses=150
      --set transport.supervision.disconnect_ms=200)
fail() {
  echo "FAIL: $*"
  for p in ${remote_pid:-} ${reader_pid:-}; do kill -9 "$p" 2>/dev/null || true; done
  exit 1
}

if [ "$mode" = noremote ]; then
  set +e
  "$bin/teleop-console" --headless --scenario "$scenario" "${sets[@]}" --duration 1 \
    --set transport.dds.connect_timeout=1 --out "$work/master" > "$work/master.out" 2>&1
  rc=$?
  set -e
  cat "$work/master.out"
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
set +e
"$bin/teleop-console" --headless --scenario "$scenario" "${sets[@]}" --duration $master_duration \
  --out "$work/master" > "$work/master.out" 2>&1 &
master_pid=$!
if [ "$mode" = kill ]; then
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
wait $master_pid
master_rc=$?
set -e
cat "$work/master.out"
[ "$mode" = kill ] || { kill -TERM $remote_pid; wait $remote_pid || true; cat "$work/remote.out"; }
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
