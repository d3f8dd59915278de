#!/bin/sh
# The main job, end to end: build the x86-64, Cortex-A7 and Cortex-M4F targets from one tree and
# prove that core/'s model arithmetic is bit-identical on all three; then identify the vehicle
# models from profile flights, fly a verified attack case of the suite with the on-board logger,
# diagnose the accident from the log alone and print the verdict and the report's path.
# The motivating example (scenarios/motivating_example.txtpb) does not crash reliably with the
# current autopilot yet (scenarios/attacks/README.md); until it does, the case flown is
# DEMO_CASE (default: the rover's defective blocked check, a what-if search over the log).
#
# usage: scripts/demo.sh            (DEMO_CASE=s02_quad_short_spoof scripts/demo.sh for spoofing)
set -eu
cd "$(dirname "$0")/.."
scripts/bootstrap.sh
JOBS=$(nproc 2>/dev/null || echo 2)
cmake --preset host > /dev/null
cmake --build --preset host -j "$JOBS"
echo
echo "== determinism: core/math + Eigen + rigid body, x86-64 vs Cortex-A7 (qemu-arm) vs Cortex-M4F (qemu-system-arm)"
tests/cross/compare_outputs.sh build/host/tests/cross/golden_vectors \
  build/host/cross-a7/tests/cross/golden_vectors build/host/cross-m4/tests/cross/golden_vectors.elf

RVPLAYER=build/host/host_tools/cli/rvplayer
OUT=${DEMO_OUT:-out/demo}
CASE=${DEMO_CASE:-c01_rover_crash_check}
SCENARIO=scenarios/attacks/$CASE.txtpb
mkdir -p "$OUT"
case "$CASE" in *rover*) VEHICLE=rover ;; *) VEHICLE=quad ;; esac
echo
if [ ! -f "$OUT/models/$VEHICLE.model" ]; then
  echo "== system identification: profile flights -> $OUT/models/{quad,rover}.model"
  scripts/make_models.sh "$RVPLAYER" "$OUT/models" > "$OUT.models.log" 2>&1 || { cat "$OUT.models.log"; exit 1; }
fi
echo "== fly $SCENARIO with the on-board logger"
"$RVPLAYER" fly "$SCENARIO" --model "$OUT/models/$VEHICLE.model" --quiet --out "$OUT/$CASE"
echo "== diagnose $OUT/$CASE/onboard.rvlog"
"$RVPLAYER" diagnose "$OUT/$CASE/onboard.rvlog" --model "$OUT/models/$VEHICLE.model" --scenario "$SCENARIO" \
  --out "$OUT/$CASE/diag"
echo "open $OUT/$CASE/diag/report.html"
