#!/usr/bin/env bash
# One master per remote, and DDS Security, between processes on loopback (docs/network.md):
#   second_master  a second headless master, started 2 s after the first on the same domain and
#                  namespace, is told the remote is busy (exit 2); the remote names it in a
#                  master_rejected event and the first master's run matches a solo run;
#   rogue          (security off) a third participant publishing commands as another master is
#                  rejected and counted, the master's run is untouched; a sniffer on lo sees the
#                  topic names in clear (the control for `secure`);
#   replay         (security off) the master's commands published again 100 ms late, some with
#                  a moved pose and an older seq: all dropped and counted, no jump, run untouched;
#   secure         a keystore made with `teleop-console keystore`, master and remote with
#                  security on: the run is clean; an unauthenticated participant and one of
#                  another keystore neither command the remote nor read its feedback; an
#                  observer identity may not publish commands; nothing of the topics' names is
#                  in clear on the wire; a remote with a missing keystore refuses to start (2);
#   wire_forge     (security off, the control) a forged copy of a command datagram (the writer's
#                  next sequence numbers, session epoch 77) injected on lo takes the remote over;
#   wire_tamper    (security on) protected datagrams re-sent as they were (replayed) and with a
#                  byte flipped (tampered): nothing reaches the remote's application, run clean.
#   dds_security.sh BIN_DIR SCENARIO WORK_DIR MODE
set -euo pipefail
source "${BASH_SOURCE[0]%/*}/logged_run.sh"  # logged_run
bin=$1 scenario=$2 work=$3 mode=$4
rm -rf "$work" && mkdir -p "$work"
domain=$(( ($$ % 200) + 20 ))
ns="s$$_$RANDOM"
# As in dds_two_process.sh: thresholds for a shared, loaded 2-core VM.
sets=(--set transport.plugin=dds --set transport.dds.domain=$domain --set transport.dds.namespace=$ns
      --set transport.supervision.stale_periods=40 --set transport.supervision.stop_misses=150
      --set transport.supervision.disconnect_ms=200)
pids=()
fail() {
  echo "FAIL: $*"
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null || true; done
  exit 1
}
py=/usr/bin/python3

start_remote() {  # OUT_NAME [extra args]
  local out=$1; shift
  "$bin/teleop-remote" --scenario "$scenario" "${sets[@]}" "$@" --out "$work/$out" --seconds 40 \
    > "$work/$out.out" 2>&1 &
  remote_pid=$!
  pids+=("$remote_pid")
}
stop_remote() {
  kill -TERM "$remote_pid"; wait "$remote_pid" || true
  cat "$work/$1.out"
}
master() {  # OUT_NAME DURATION [extra args]; exit code in $master_rc
  local out=$1 dur=$2; shift 2
  logged_run "$work/$out.out" "$bin/teleop-console" --headless --scenario "$scenario" "${sets[@]}" \
    "$@" --duration "$dur" --out "$work/$out"
  master_rc=$rc
}
check_clean_master() {  # OUT_NAME ROWS: exit 0, complete log, no loss, no outage events
  [ "$master_rc" -eq 0 ] || fail "$1: exit code $master_rc"
  local rows=$(($(wc -l < "$work/$1/log.csv") - 1))
  [ "$rows" -eq "$2" ] || fail "$1: log has $rows rows"
  grep -q "link       dds: .* lost 0 / 0" "$work/$1.out" || fail "$1: losses"
  for k in link_controlled_stop link_disconnected link_bad_packet; do
    ! grep -q "\"kind\": \"$k\"" "$work/$1/events.jsonl" || fail "$1: $k"
  done
}
root=$([ "$(id -u)" -eq 0 ] && echo 1 || echo 0)  # raw sockets on lo need root (CI runs as root)
sniff() {  # SECONDS OUT: counts RTPS datagrams on lo and those naming this run's topics
  rm -f "$work/$2.ready"
  if [ $root = 0 ]; then
    echo "not root: no sniffer (skipped)" > "$work/$2"
    sniff_pid=$(sh -c 'echo $$')  # nothing to wait for
    return 0
  fi
  $py - "$ns" "$1" "$work/$2.ready" > "$work/$2" <<'PY' &
import socket, sys, time
s = socket.socket(socket.AF_PACKET, socket.SOCK_RAW, socket.ntohs(0x0003))
s.bind(("lo", 0))
s.settimeout(0.2)
open(sys.argv[3], "w").close()  # bound: the caller may start the participants
ns, end = sys.argv[1].encode(), time.time() + float(sys.argv[2])
rtps = clear = 0
while time.time() < end:
    try:
        pkt = s.recv(65535)
    except socket.timeout:
        continue
    if pkt[12:14] != b"\x08\x00":
        continue
    ip = pkt[14:]
    if ip[9] != 17:
        continue
    payload = ip[(ip[0] & 15) * 4 + 8:]
    if payload[:4] == b"RTPS":
        rtps += 1
        clear += ns in payload or b"teleop_msgs" in payload
print(f"rtps {rtps} clear {clear}")
PY
  sniff_pid=$!
  pids+=("$sniff_pid")
  for _ in $(seq 100); do [ -e "$work/$2.ready" ] && return 0; sleep 0.05; done
  fail "the sniffer did not start (it needs root for a raw socket)"
}

case $mode in
second_master)
  # The reference: the same run alone, with a fresh remote (the robot starts where it starts).
  start_remote solo_remote
  master solo 4
  check_clean_master solo 4000
  stop_remote solo_remote
  start_remote remote
  "$bin/teleop-console" --headless --scenario "$scenario" "${sets[@]}" --duration 4 \
    --out "$work/first" > "$work/first.out" 2>&1 &
  first_pid=$!
  pids+=("$first_pid")
  sleep 2  # the issue's new user: a second master two seconds later
  master second 4 --set transport.dds.connect_timeout=5
  [ "$master_rc" -eq 2 ] || fail "second master: exit code $master_rc, expected 2"
  grep -q "is busy: it serves another master" "$work/second.out" || fail "no busy error"
  set +e; wait "$first_pid"; master_rc=$?; set -e
  cat "$work/first.out"
  check_clean_master first 4000
  stop_remote remote
  cat "$work/remote/remote_events.jsonl"
  $py - "$work/remote" "$work/solo/log.csv" "$work/first/log.csv" <<'PY' || fail "binding"
import csv, json, sys
ev = [json.loads(l) for l in open(sys.argv[1] + "/remote_events.jsonl")]
bound = [e["master"] for e in ev if e["kind"] == "master_bound"]
rejected = [e for e in ev if e["kind"] == "master_rejected"]
released = [e for e in ev if e["kind"] == "master_released"]
assert len(bound) == 1 and len(released) == 1, (bound, released)
assert rejected and all(e["master"] not in bound and e["serving"] == bound[0] for e in rejected), rejected
# While the first master is bound its seq only grows: nobody else's commands were applied.
rows = list(csv.DictReader(open(sys.argv[1] + "/remote_log.csv")))
seqs = [int(r["master_seq"]) for r in rows if int(r["master_seq"]) > 0]
back = sum(1 for i in range(1, len(seqs)) if seqs[i] < seqs[i - 1])
assert back == 0 and seqs[-1] == 4000, (back, seqs[-1])
assert int(rows[-1]["rejected"]) >= 1, rows[-1]["rejected"]
# The first master's run is the solo run within the loop's timing: two real-time runs on this
# VM differ by a stalled tick here and there (measured solo vs solo: RMS 0.10 N, up to 0.37 N
# with a stall, peak 8.0-8.2 N, up to 8.8 N under ctest's load), never by a second master's
# commands (checked above, exactly). Issue #19's second master broke the chalk at -116 N.
solo = [float(r["f_e_z"]) for r in csv.DictReader(open(sys.argv[2]))]
first = [float(r["f_e_z"]) for r in csv.DictReader(open(sys.argv[3]))]
rms = (sum((a - b) ** 2 for a, b in zip(solo, first)) / len(solo)) ** 0.5
ps, pf = max(map(abs, solo)), max(map(abs, first))
print(f"rejected {rows[-1]['rejected']} packet(s) of {len(rejected)} session(s); peak |f_e_z| solo "
      f"{ps:.2f} N, first {pf:.2f} N; RMS difference {rms:.3f} N")
assert abs(ps - pf) < 0.1 * ps and rms < 0.1 * ps
PY
  ;;
rogue)
  start_remote remote
  "$bin/teleop-console" --headless --scenario "$scenario" "${sets[@]}" --duration 4 \
    --out "$work/master" > "$work/master.out" 2>&1 &
  master_pid=$!
  pids+=("$master_pid")
  sleep 1  # once the master is bound (a rogue first would be the bound one, and the master busy)
  sniff 2 sniff.out  # sees the rogue's discovery
  "$bin/net_peer_probe" rogue $domain "$ns" 2.5 > "$work/probe.out" 2>&1 &
  probe_pid=$!
  pids+=("$probe_pid")
  set +e; wait "$master_pid"; master_rc=$?; set -e
  cat "$work/master.out"
  wait "$probe_pid" || fail "probe: $(cat "$work/probe.out")"
  wait "$sniff_pid" 2>/dev/null || true
  check_clean_master master 4000
  stop_remote remote
  cat "$work/probe.out" "$work/sniff.out"
  grep -q '"kind": "master_rejected"' "$work/remote/remote_events.jsonl" || fail "no master_rejected"
  rejected=$(tail -1 "$work/remote/remote_log.csv" | awk -F, '{print $(NF-1)}')
  [ "$rejected" -gt 1000 ] || fail "only $rejected rogue commands rejected"
  # Without security anyone on the domain reads the feedback, and the names travel in clear.
  grep -Eq "feedback [1-9]" "$work/probe.out" || fail "the rogue read no feedback"
  [ $root = 0 ] || grep -Eq "clear [1-9]" "$work/sniff.out" || fail "the sniffer saw nothing in clear"
  ;;
replay)
  start_remote remote
  "$bin/net_peer_probe" replay $domain "$ns" 4 > "$work/probe.out" 2>&1 &
  probe_pid=$!
  pids+=("$probe_pid")
  master master 4
  wait "$probe_pid" || fail "probe: $(cat "$work/probe.out")"
  check_clean_master master 4000
  stop_remote remote
  cat "$work/probe.out"
  grep -q '"kind": "replayed_dropped"' "$work/remote/remote_events.jsonl" || fail "no event"
  $py - "$work/remote/remote_log.csv" "$work/probe.out" <<'PY' || fail "replays"
import csv, re, sys
rows = list(csv.DictReader(open(sys.argv[1])))
written = int(re.search(r"written (\d+)", open(sys.argv[2]).read()).group(1))
replayed = int(rows[-1]["replayed"])
# The tampered copies are 5 cm beside the master's pose: had one been applied, p_c would leave
# the master's path (0.1 mm in y over these 4 s; the command rate limit moves it 1 mm a tick).
y = [float(r["p_c_y"]) for r in rows]
seq = [int(r["master_seq"]) for r in rows if int(r["master_seq"]) > 0]
back = sum(1 for i in range(1, len(seq)) if seq[i] < seq[i - 1])
print(f"replayed copies written {written}, dropped {replayed}; p_c_y range "
      f"{(max(y) - min(y)) * 1e3:.3f} mm; applied seq went back {back} times")
assert written > 2000 and replayed >= written - 50 and back == 0 and max(y) - min(y) < 0.5e-3
PY
  ;;
secure)
  ks=$work/keystore other=$work/other
  "$bin/teleop-console" keystore create "$ks"
  for who in master remote observer; do "$bin/teleop-console" keystore add-identity $who --keystore "$ks"; done
  "$bin/teleop-console" keystore create "$other" > /dev/null
  "$bin/teleop-console" keystore add-identity master --keystore "$other" > /dev/null
  "$bin/teleop-console" keystore check remote --keystore "$ks" --domain $domain
  # A remote whose keystore is missing refuses to start, naming it.
  logged_run "$work/missing.out" "$bin/teleop-remote" --scenario "$scenario" "${sets[@]}" \
    --seconds 5 --set transport.dds.security.keystore="$work/nowhere" \
    --set transport.dds.security.identity=remote
  [ $rc -eq 2 ] || fail "a missing keystore: exit code $rc"
  grep -q "transport.dds.security.*nowhere: no such keystore directory" "$work/missing.out" ||
    fail "the error does not name the keystore"
  # The sniffer sees the secure pair alone, from before the first participant (every discovery
  # message) into the run; the probes come after it (a plain one announces its own topics in
  # clear, which says nothing about the secure pair).
  sniff 3 sniff.out
  start_remote remote --set transport.dds.security.keystore="$ks" --set transport.dds.security.identity=remote
  "$bin/teleop-console" --headless --scenario "$scenario" "${sets[@]}" --duration 4 \
    --set transport.dds.security.keystore="$ks" --set transport.dds.security.identity=master \
    --out "$work/master" > "$work/master.out" 2>&1 &
  master_pid=$!
  pids+=("$master_pid")
  wait "$sniff_pid" 2>/dev/null || true
  probe() {  # NAME [KEYSTORE IDENTITY]: 3 s, while the remote serves the master
    local name=$1; shift
    "$bin/net_peer_probe" rogue $domain "$ns" 3 "$@" > "$work/$name.out" 2>&1 &
    pids+=("$!")
    eval "${name}_pid=$!"
  }
  probe unauthenticated
  probe foreign "$other" master
  probe observer "$ks" observer
  set +e; wait "$master_pid"; master_rc=$?; set -e
  cat "$work/master.out"
  for p in unauthenticated foreign; do
    wait "$(eval echo \$${p}_pid)" || fail "$p probe: $(cat "$work/$p.out")"
  done
  set +e; wait "$observer_pid"; observer_rc=$?; set -e
  check_clean_master master 4000
  grep -q "connected  remote [0-9a-f]* on rt/$ns/feedback, domain $domain, security on: identity 'master' (CN=master, role master" \
    "$work/master.out" || fail "the master does not say who is connected, securely"
  stop_remote remote
  cat "$work/unauthenticated.out" "$work/foreign.out" "$work/observer.out" "$work/sniff.out"
  grep -q "security on: identity 'remote'" "$work/remote.out" || fail "remote not secure"
  for p in unauthenticated foreign; do
    grep -q "feedback 0, .* matched readers 0" "$work/$p.out" || fail "$p reached the remote"
  done
  [ "$observer_rc" -eq 2 ] && grep -q "refused" "$work/observer.out" ||
    fail "an observer could publish commands (exit $observer_rc)"
  ! grep -q "master_rejected" "$work/remote/remote_events.jsonl" || fail "a rogue command got through"
  [ "$(tail -1 "$work/remote/remote_log.csv" | awk -F, '{print $(NF-1)}')" -eq 0 ] ||
    fail "the remote saw rogue commands"
  [ $root = 0 ] || grep -Eq "rtps [1-9][0-9]{2,} clear 0$" "$work/sniff.out" ||
    fail "topic names in clear: $(cat "$work/sniff.out")"
  ;;
wire_forge|wire_tamper)
  # Datagrams changed on the wire (tests/net/wire_inject.py). Without security a forged copy of
  # the master's command takes the remote over (the control: the injection reaches it); with
  # security replayed and tampered copies of the protected datagrams change nothing.
  [ $root = 1 ] || { echo "SKIP: injecting datagrams on lo needs root"; exit 77; }
  remote_sec=() master_sec=()
  if [ $mode = wire_tamper ]; then
    ks=$work/keystore
    "$bin/teleop-console" keystore create "$ks" > /dev/null
    for who in master remote; do "$bin/teleop-console" keystore add-identity $who --keystore "$ks" > /dev/null; done
    remote_sec=(--set transport.dds.security.keystore="$ks" --set transport.dds.security.identity=remote)
    master_sec=(--set transport.dds.security.keystore="$ks" --set transport.dds.security.identity=master)
  fi
  start_remote remote "${remote_sec[@]}"
  "$bin/teleop-console" --headless --scenario "$scenario" "${sets[@]}" "${master_sec[@]}" \
    --duration 4 --out "$work/master" > "$work/master.out" 2>&1 &
  master_pid=$!
  pids+=("$master_pid")
  for _ in $(seq 200); do grep -q '"master_connected"' "$work/remote/remote_events.jsonl" 2>/dev/null && break; sleep 0.05; done
  sleep 0.5
  $py "$(dirname "$0")/wire_inject.py" ${mode#wire_} $domain 2 "$work/inject.out" ||
    fail "nothing to inject: $(cat "$work/inject.out" 2>/dev/null)"
  set +e; wait "$master_pid"; master_rc=$?; set -e
  cat "$work/master.out" "$work/inject.out"
  stop_remote remote
  grep -v '"kind": "replayed_dropped"' "$work/remote/remote_events.jsonl"
  ev=$work/remote/remote_events.jsonl
  last=$(tail -1 "$work/remote/remote_log.csv")
  if [ $mode = wire_forge ]; then
    grep -q '"kind": "master_bound", .*"session": 77' "$ev" || fail "the forged datagram did not reach the remote"
    [ "$(echo "$last" | awk -F, '{print $NF}')" -gt 100 ] || fail "the real master was not locked out"
    echo "without security the forged session took the remote over (as expected)"
  else
    check_clean_master master 4000
    [ "$(grep -c '"kind": "master_bound"' "$ev")" -eq 1 ] || fail "a second binding"
    [ "$(echo "$last" | awk -F, '{print $(NF-1) + $NF + $7}')" -eq 0 ] ||
      fail "rejected/replayed/bad packets reached the remote: $last"
  fi
  ;;
*) fail "unknown mode $mode" ;;
esac
echo PASS
