#!/bin/sh
# The main job, end to end: build the x86-64, Cortex-A7 and Cortex-M4F targets from one tree and
# prove that core/'s model arithmetic is bit-identical on all three; identify the vehicle models
# from profile flights; then the mission itself on the paper's motivating example
# (scenarios/motivating_example.txtpb): fly it with the on-board logger (it crashes), fly it
# without the tampered update and without the gust (no crash either way), diagnose the crash from
# the on-board log alone and print the verdict and the report's path.
# Then further attack cases of the suite, DEMO_CASES (default: the quad whose horizontal velocity
# gain is tampered among nine legitimate updates, the rover whose L1 period is, the rover's
# defective blocked check - all three the what-if search over events and thresholds - and the
# quad's split-second gyro spoof - the spoofing analysis along the SCG), each flown and diagnosed.
# Then the first case's log is pulled off the vehicle over real SocketCAN (offload_server_linux
# in a QEMU guest) and its copy diagnosed. Last, the whole attack suite (scenarios/attacks/) runs
# through `rvplayer eval attacks`, which prints the paper's Table VIII for RVPlayer and the SS and
# MAYDAY baselines.
#
# usage: scripts/demo.sh            (DEMO_CASES=c01_rover_crash_check scripts/demo.sh for one)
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
CASES=${DEMO_CASES:-${DEMO_CASE:-p01_quad_square_vel_p p02_rover_zigzag_l1_period c01_rover_crash_check s02_quad_short_spoof}}
mkdir -p "$OUT"
echo
# Always re-identified (about 15 s): a model cached from an older build would carry that build's
# E_max and coefficients into this one's logger and replayer.
echo "== system identification: profile flights -> $OUT/models/{quad,rover}.model"
scripts/make_models.sh "$RVPLAYER" "$OUT/models" > "$OUT.models.log" 2>&1 || { cat "$OUT.models.log"; exit 1; }
echo
# expect_accident DIR true|false WHAT: the demo's claims are checked, not only printed.
expect_accident() {
  grep -q "\"accident\": $2" "$1/accident.json" || {
    echo "demo: expected \"accident\": $2 $3 ($1/accident.json)" >&2
    exit 1
  }
}
echo "== the motivating example (scenarios/motivating_example.txtpb): a tampered velocity gain, a gust at a sharp turn"
ME=scenarios/motivating_example.txtpb
MOUT=$OUT/motivating_example
"$RVPLAYER" fly "$ME" --model "$OUT/models/quad.model" --quiet --out "$MOUT"
expect_accident "$MOUT" true "with both causes"
printf 'without the tampered update: '; "$RVPLAYER" fly "$ME" --quiet --disable-event 1 --out "${MOUT}_untampered"
expect_accident "${MOUT}_untampered" false "without the tampered update"
printf 'without the gust:            '; "$RVPLAYER" fly "$ME" --quiet --disable-gust 0 --out "${MOUT}_calm"
expect_accident "${MOUT}_calm" false "without the gust"
echo "== diagnose $MOUT/onboard.rvlog (with the identified model, the site's map and planned mission, and the crash's genuine state, accident.json)"
"$RVPLAYER" diagnose "$MOUT/onboard.rvlog" --model "$OUT/models/quad.model" --scenario "$ME" --out "$MOUT/diag" \
  > "$MOUT/diagnose.txt"
cat "$MOUT/diagnose.txt"
grep -q 'root cause: parameter update PSC_VELXY_P 0.6→5.7 at t=9.0 s' "$MOUT/diagnose.txt" || {
  echo "demo: the diagnosis did not name the tampered update (event 1, PSC_VELXY_P at t=9 s)" >&2
  exit 1
}
echo "open $MOUT/diag/report.html"
for CASE in $CASES; do
  SCENARIO=scenarios/attacks/$CASE.txtpb
  case "$CASE" in *rover*) VEHICLE=rover ;; *) VEHICLE=quad ;; esac
  echo
  echo "== fly $SCENARIO with the on-board logger"
  "$RVPLAYER" fly "$SCENARIO" --model "$OUT/models/$VEHICLE.model" --quiet --out "$OUT/$CASE"
  echo "== diagnose $OUT/$CASE/onboard.rvlog"
  "$RVPLAYER" diagnose "$OUT/$CASE/onboard.rvlog" --model "$OUT/models/$VEHICLE.model" --scenario "$SCENARIO" \
    --out "$OUT/$CASE/diag"
  echo "open $OUT/$CASE/diag/report.html"
done

# The log as a forensics engineer gets it: pulled off the vehicle over CAN. The Cortex-A7 vehicle
# build serves the first case's card image on a real kernel CAN bus (vcan0 in a QEMU guest,
# scripts/vm_can.sh) and `rvplayer offload pull` copies it; the copy is diagnosed again.
A7_SERVER=build/host/cross-a7/platform/linux/offload_server_linux
X86_SERVER=build/host/platform/linux/offload_server_linux
pull_over_can() {  # pull_over_can SERVER [qemu-arm]
  echo
  echo "== CAN offload: $1 serves $OFF/onboard.rvlog on vcan0 (QEMU guest); rvplayer offload pull copies it"
  RC=0
  scripts/vm_can.sh scripts/offload_guest.sh "$PWD/$RVPLAYER" "$PWD/$1" "$PWD/$OFF/onboard.rvlog" \
    "$PWD/$OFF/pulled.rvlog" ${2:-} || RC=$?
}
offload_case() {  # offload_case CASE: pull CASE's card image over CAN and diagnose the copy
  OFF=$OUT/$1
  RC=1
  if [ -x "$A7_SERVER" ]; then
    pull_over_can "$A7_SERVER" qemu-arm
    [ "$RC" = 0 ] || [ "$RC" = 77 ] || echo "(the Cortex-A7 server failed with status $RC; the x86-64 build serves instead)"
  fi
  if [ "$RC" != 0 ] && [ "$RC" != 77 ]; then pull_over_can "$X86_SERVER"; fi
  if [ "$RC" = 77 ]; then
    echo "(CAN offload skipped: this machine cannot boot the guest, see above)"
  elif [ "$RC" != 0 ]; then
    exit "$RC"
  else
    cmp "$OFF/onboard.rvlog" "$OFF/pulled.rvlog" && echo "the pulled copy is the card's image, byte for byte"
    case "$1" in *rover*) VEHICLE=rover ;; *) VEHICLE=quad ;; esac
    "$RVPLAYER" diagnose "$OFF/pulled.rvlog" --model "$OUT/models/$VEHICLE.model" --scenario "scenarios/attacks/$1.txtpb" \
      --out "$OFF/diag_pulled" 2>/dev/null | tail -2
  fi
}
set -- $CASES
if [ $# = 0 ]; then
  echo
  echo "(CAN offload skipped: DEMO_CASES names no attack case to pull)"
else
  offload_case "$1"
fi

echo
echo "== the attack suite, scenarios/attacks/ (Table VIII: RVPlayer vs the SS and MAYDAY baselines)"
"$RVPLAYER" eval attacks --quad-model "$OUT/models/quad.model" --rover-model "$OUT/models/rover.model"
