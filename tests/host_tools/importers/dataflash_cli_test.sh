#!/bin/sh
# The CLI path of `rvplayer import ardupilot` (a few seconds: rover flights are 50 Hz): a rover
# model identified from two short profile flights; the importer test's fixture writer leaves
# rover_square.bin (a field-simulator flight written as DataFlash); the import must exit 0, write
# onboard.rvlog (readable by `rvplayer log stats`, every imported event in it) and an import report
# naming the mapped message types; a torn copy imports with the tear reported; a file that is not
# DataFlash exits 1 naming file and offset, nothing written; usage errors exit 2. A copy with one
# flipped TimeUS bit (rover_square_flipped.bin) imports whole with the damage counted and
# `rvplayer replay` takes it; the quad fixture (ArduCopter) imported with --rover and a rover
# model is refused, naming both, unless --ignore-log-vehicle, which the report then records.
# Registered in ctest as host_tools_import_ardupilot_cli.
# usage: dataflash_cli_test.sh RVPLAYER IMPORT_TEST SCENARIO_DIR WORK_DIR
set -eu
RVP=$1
IMPORT_TEST=$2
SC=$3
WORK=$4
rm -rf "$WORK"
mkdir -p "$WORK/bin"
fail() { echo "FAIL: $*" >&2; exit 1; }

sh "$(dirname "$0")/quick_model.sh" "$RVP" "$SC" rover "$WORK" "$WORK/rover.model"
RVP_DATAFLASH_FIXTURE_DIR="$WORK/bin" "$IMPORT_TEST" \
  --gtest_filter='*RoverFlightIsDetected*:*FileImportIsTheByteImport*:*OneFlippedTimeBit*' >/dev/null \
  || fail "fixture writer exited $?"
BIN="$WORK/bin/rover_square.bin"
[ -s "$BIN" ] || fail "no fixture $BIN"

"$RVP" import ardupilot "$BIN" --model "$WORK/rover.model" --out "$WORK/imp" > "$WORK/out.txt" \
  || fail "import exited $?"
grep -q "^imported .*: rover, [0-9]* ticks" "$WORK/out.txt" || fail "summary: $(cat "$WORK/out.txt")"
[ -s "$WORK/imp/onboard.rvlog" ] || fail "no onboard.rvlog"
grep -q "^  XKF1 " "$WORK/imp/import_report.txt" || fail "report lacks XKF1"
grep -q "^firmware: ArduRover" "$WORK/imp/import_report.txt" || fail "report lacks the firmware"
"$RVP" log stats "$WORK/imp/onboard.rvlog" > "$WORK/stats.txt" || fail "log stats exited $?"
N=$(sed -n 's/^events: //p' "$WORK/imp/import_report.txt")
[ "${N:-0}" -gt 5 ] || fail "events imported: '$N'"
grep -Eq "^event +$N " "$WORK/stats.txt" || fail "events in the log, want $N: $(grep event "$WORK/stats.txt")"

head -c 300000 "$BIN" > "$WORK/torn.bin"
"$RVP" import ardupilot "$WORK/torn.bin" --model "$WORK/rover.model" --out "$WORK/torn" > "$WORK/torn.txt" \
  || fail "torn import exited $?"
grep -q "torn" "$WORK/torn/import_report.txt" || fail "tear not reported"

set +e
"$RVP" import ardupilot "$SC/rover_square.txtpb" --model "$WORK/rover.model" --out "$WORK/bad" 2> "$WORK/err.txt"
rc=$?
set -e
[ "$rc" = 1 ] || fail "not DataFlash: exit $rc, want 1"
grep -q "rover_square.txtpb: offset 0: not a DataFlash log" "$WORK/err.txt" || fail "message: $(cat "$WORK/err.txt")"
[ ! -e "$WORK/bad/onboard.rvlog" ] || fail "a log was written for a bad input"

FLIP="$WORK/bin/rover_square_flipped.bin"
[ -s "$FLIP" ] || fail "no fixture $FLIP"
"$RVP" import ardupilot "$FLIP" --model "$WORK/rover.model" --out "$WORK/flip" > "$WORK/flip.txt" \
  || fail "flipped import exited $?"
# The old import said "2001 ticks (281475017 s at 50 Hz)" and dropped 1999 samples as back in time.
grep -Eq "^imported .*: rover, [0-9]* ticks \([0-9]{1,3} s at 50 Hz\)" "$WORK/flip.txt" || fail "summary: $(cat "$WORK/flip.txt")"
grep -q "1 sensor/estimate/output samples had a TimeUS off their stream's timeline" "$WORK/flip/import_report.txt" \
  || fail "damage not counted"
! grep -q "back in time" "$WORK/flip/import_report.txt" || fail "samples dropped as back in time"
"$RVP" replay "$WORK/flip/onboard.rvlog" --model "$WORK/rover.model" --out "$WORK/flip_replay" > "$WORK/flip_replay.txt" 2>&1 \
  || fail "replay of the flipped import exited $?: $(cat "$WORK/flip_replay.txt")"

QUAD="$WORK/bin/quad_square.bin"
[ -s "$QUAD" ] || fail "no fixture $QUAD"
set +e
"$RVP" import ardupilot "$QUAD" --model "$WORK/rover.model" --rover --out "$WORK/as_rover" 2> "$WORK/err2.txt"
rc=$?
set -e
[ "$rc" = 1 ] || fail "an ArduCopter log imported as a rover: exit $rc, want 1"
grep -q "the log says it is a copter (firmware 'ArduCopter V4.5.7 (fixture)'), not a rover as --rover asks" \
  "$WORK/err2.txt" || fail "message: $(cat "$WORK/err2.txt")"
[ ! -e "$WORK/as_rover/onboard.rvlog" ] || fail "a log was written for a refused import"
"$RVP" import ardupilot "$QUAD" --model "$WORK/rover.model" --rover --ignore-log-vehicle --out "$WORK/as_rover" > /dev/null \
  || fail "import with --ignore-log-vehicle exited $?"
grep -q -- "--ignore-log-vehicle: imported although the log says it is a copter" "$WORK/as_rover/import_report.txt" \
  || fail "the override is not in the report"

for args in "ardupilot $BIN --out $WORK/u" "ardupilot --model x --out y" "ardupilot $BIN --model x --out y --bogus" "nosuchformat"; do
  set +e
  # shellcheck disable=SC2086
  "$RVP" import $args 2>/dev/null
  rc=$?
  set -e
  [ "$rc" = 2 ] || fail "usage error '$args': exit $rc, want 2"
done
"$RVP" import ardupilot --help | grep -q "RCOU" || fail "help does not say what is mapped"
"$RVP" import ardupilot --help | grep -q -- "--ignore-log-vehicle imports it anyway" || fail "help lacks the override"
echo "ok"
