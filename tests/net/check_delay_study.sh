#!/usr/bin/env bash
# The shipped delay study (resources/scenarios/delay-stiff-passivity-{off,po_pc}.yaml; docs/network.md):
# over 100 ms round trip with 10% loss and a stiff coupling, the loop without passivity keeps
# hammering the board after the writing is done (a limit cycle); with po_pc it comes to rest.
# Checks the board-normal force RMS over 15-25 s (the writing ends before 12 s):
# off >= 1 N, po_pc <= 0.5 N, and off >= 4x po_pc.
#   check_delay_study.sh BIN_DIR SCENARIO_DIR WORK_DIR
set -euo pipefail
bin=$1 scenarios=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
for m in off po_pc; do
  "$bin/teleop-console" --headless --quiet --duration 25 \
    --scenario "$scenarios/delay-stiff-passivity-$m.yaml" --out "$work/$m"
done
/usr/bin/python3 - "$work" <<'PY'
import csv, math, sys
rms = {}
for m in ("off", "po_pc"):
    f = [float(r["f_ee_z"]) for i, r in enumerate(csv.DictReader(open(f"{sys.argv[1]}/{m}/log.csv")))
         if i >= 15000]
    rms[m] = math.sqrt(sum(x * x for x in f) / len(f))
print(f"board-normal force RMS over 15-25 s: off {rms['off']:.2f} N, po_pc {rms['po_pc']:.2f} N")
ok = rms["off"] >= 1.0 and rms["po_pc"] <= 0.5 and rms["off"] >= 4 * rms["po_pc"]
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
PY
