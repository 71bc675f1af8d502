#!/bin/sh
# The delayed-link passivity study of docs/network.md#time-domain-passivity: scenario B over
# 50 ms + 50 ms with 10% loss, passivity off / po_pc / tdpa, on B's feedback and on a stiffer
# coupling (K_h 300 N/m, D_h 0) with the default and a lightly damped hand. Prints the table.
# Usage (from the repository root): tests/net/passivity_study.sh [build/default/bin] [out dir]
set -e
BIN=${1:-build/default/bin}
OUT=${2:-/tmp/passivity-study}
B=resources/scenarios/B-virtual-feedback.yaml
run() {
  name=$1
  shift
  "$BIN/teleop-console" --headless --quiet --scenario $B --out "$OUT/$name" "$@" || true
}
run B-ideal
for m in off po_pc tdpa; do
  link="--set transport.delay_ms=50 --set transport.loss=0.1 --set passivity.mode=$m"
  run B-$m $link --set passivity.power_scale=100
  stiff="--set feedback.stiffness=300 --set feedback.damping=0 --set passivity.power_scale=8.33"
  run Kh300-$m $link $stiff
  run Kh300-hand4-$m $link $stiff --set "device.population.hand_damping=[4,4,4]"
done
TABLE=$(cd "$(dirname "$0")" && pwd)/passivity_table.py
cd "$OUT"
/usr/bin/python3 "$TABLE" B-ideal B-off B-po_pc B-tdpa Kh300-off Kh300-po_pc Kh300-tdpa \
  Kh300-hand4-off Kh300-hand4-po_pc Kh300-hand4-tdpa
