#!/usr/bin/env bash
# The GUI as the master of a networked run: teleop-remote serves the robot side over Cyclone DDS
# on loopback, the console's GUI (under Xvfb) drives it for a few seconds. Checks that the GUI
# exits 0 with its screenshot and that the remote was driven into contact by the GUI's commands.
#   dds_gui.sh BIN_DIR SCENARIO WORK_DIR
set -euo pipefail
bin=$1 scenario=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
domain=$(( ($$ % 200) + 20 ))
ns="g$$_$RANDOM"
sets=(--set transport.plugin=dds --set transport.dds.domain=$domain --set transport.dds.namespace=$ns
      --set transport.supervision.stale_periods=40 --set transport.supervision.stop_misses=150)
"$bin/teleop-remote" --scenario "$scenario" "${sets[@]}" --out "$work/remote" --seconds 30 \
  > "$work/remote.out" 2>&1 &
remote_pid=$!
trap 'kill -9 $remote_pid 2>/dev/null || true' EXIT
rc=0
xvfb-run -a -s "-screen 0 1280x800x24" "$bin/teleop-console" --scenario "$scenario" "${sets[@]}" \
  --run-for 5 --screenshot "$work/gui.png" > "$work/gui.out" 2>&1 || rc=$?
kill -TERM $remote_pid; wait $remote_pid || true
cat "$work/gui.out" "$work/remote.out"
[ $rc -eq 0 ] || { echo "FAIL: the GUI exited $rc"; exit 1; }
[ -s "$work/gui.png" ] || { echo "FAIL: no screenshot"; exit 1; }
/usr/bin/python3 - "$work/remote/remote_log.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
seq = max(int(r["master_seq"]) for r in rows)
force = max(abs(float(r["f_e_z"])) for r in rows)
print(f"remote: {len(rows)} ticks, last master command {seq}, largest contact force {force:.1f} N")
# The demo touches the wall at 2.6 s and presses to ~10 N: a GUI master must have got it there.
sys.exit(0 if seq >= 3000 and force > 5.0 else 1)
PY
echo PASS
