#!/bin/sh
# The CLI path of `rvplayer import ardupilot` (a few seconds: rover flights are 50 Hz): a rover
# model identified from two short profile flights; the importer test's fixture writer leaves
# rover_square.bin (a field-simulator flight written as DataFlash); the import must exit 0, write
# onboard.rvlog (readable by `rvplayer log stats`, every imported event in it) and an import report
# naming the mapped message types; a torn copy imports with the tear reported; a file that is not
# DataFlash exits 1 naming file and offset, nothing written; usage errors exit 2.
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
RVP_DATAFLASH_FIXTURE_DIR="$WORK/bin" "$IMPORT_TEST" --gtest_filter='*RoverFlightIsDetected*' >/dev/null \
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

for args in "ardupilot $BIN --out $WORK/u" "ardupilot --model x --out y" "ardupilot $BIN --model x --out y --bogus" "nosuchformat"; do
  set +e
  # shellcheck disable=SC2086
  "$RVP" import $args 2>/dev/null
  rc=$?
  set -e
  [ "$rc" = 2 ] || fail "usage error '$args': exit $rc, want 2"
done
"$RVP" import ardupilot --help | grep -q "RCOU" || fail "help does not say what is mapped"
echo "ok"
