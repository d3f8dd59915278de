#!/bin/sh
# The CLI path of `rvplayer import px4`: a quad model identified from two profile flights; the
# importer test's fixture writer leaves quad_square.ulg (a field-simulator flight written as a PX4
# ULog); the import must exit 0, write onboard.rvlog (readable by `rvplayer log stats`, every
# imported event in it) and an import report naming topics, unmapped parameters and warnings; a
# torn copy imports with the tear reported; a file that is not a ULog exits 1 naming file and
# offset, nothing written; usage errors exit 2; --help says what is mapped from which topic.
# Registered in ctest as host_tools_import_px4_cli.
# usage: ulog_cli_test.sh RVPLAYER IMPORT_TEST SCENARIO_DIR WORK_DIR
set -eu
RVP=$1
IMPORT_TEST=$2
SC=$3
WORK=$4
rm -rf "$WORK"
mkdir -p "$WORK/ulg"
fail() { echo "FAIL: $*" >&2; exit 1; }

sh "$(dirname "$0")/quick_model.sh" "$RVP" "$SC" quad "$WORK" "$WORK/quad.model"
RVP_ULOG_SEED_DIR="$WORK/ulg" "$IMPORT_TEST" --gtest_filter='*ImportsOntoItsOwnTicks*' >/dev/null \
  || fail "fixture writer exited $?"
ULG="$WORK/ulg/quad_square.ulg"
[ -s "$ULG" ] || fail "no fixture $ULG"

"$RVP" import px4 "$ULG" --model "$WORK/quad.model" --out "$WORK/imp" > "$WORK/out.txt" || fail "import exited $?"
grep -q "^imported .*: quad, [0-9]* topics, [0-9]* ticks" "$WORK/out.txt" || fail "summary: $(cat "$WORK/out.txt")"
[ -s "$WORK/imp/onboard.rvlog" ] || fail "no onboard.rvlog"
grep -q "^  sensor_combined 0 [0-9]* 400.0 Hz yes" "$WORK/imp/import_report.txt" || fail "report lacks sensor_combined"
grep -q "SYS_AUTOSTART=4001 initial" "$WORK/imp/import_report.txt" || fail "report lacks the unmapped parameter"
grep -q "param PSC_VELXY_P 2 -> 1.8" "$WORK/imp/import_report.txt" || fail "report lacks the mapped parameter"
"$RVP" log stats "$WORK/imp/onboard.rvlog" > "$WORK/stats.txt" || fail "log stats exited $?"
N=$(sed -n 's/^events (\([0-9]*\)):$/\1/p' "$WORK/imp/import_report.txt")
[ "${N:-0}" -gt 5 ] || fail "events imported: '$N'"
grep -Eq "^event +$N " "$WORK/stats.txt" || fail "events in the log, want $N: $(grep event "$WORK/stats.txt")"

head -c 300001 "$ULG" > "$WORK/torn.ulg"  # ends inside a message
"$RVP" import px4 "$WORK/torn.ulg" --model "$WORK/quad.model" --out "$WORK/torn" > "$WORK/torn.txt" \
  || fail "torn import exited $?"
grep -q "torn message at byte" "$WORK/torn/import_report.txt" || fail "tear not reported"

set +e
"$RVP" import px4 "$SC/quad_square.txtpb" --model "$WORK/quad.model" --out "$WORK/bad" 2> "$WORK/err.txt"
rc=$?
set -e
[ "$rc" = 1 ] || fail "not a ULog: exit $rc, want 1"
grep -q "quad_square.txtpb: byte offset 0: expected the ULog magic" "$WORK/err.txt" || fail "message: $(cat "$WORK/err.txt")"
[ ! -e "$WORK/bad/onboard.rvlog" ] || fail "a log was written for a bad input"
set +e
"$RVP" import px4 "$ULG" --model "$WORK/quad.model" --rover --out "$WORK/rover" 2> "$WORK/err2.txt"
rc=$?
set -e
[ "$rc" = 1 ] || fail "quad model for a rover import: exit $rc, want 1"

for args in "px4 $ULG --out $WORK/u" "px4 --model x --out y" "px4 $ULG --model x --out y --bogus"; do
  set +e
  # shellcheck disable=SC2086
  "$RVP" import $args 2>/dev/null
  rc=$?
  set -e
  [ "$rc" = 2 ] || fail "usage error '$args': exit $rc, want 2"
done
"$RVP" import px4 --help | grep -q "vehicle_local_position x,y,z" || fail "help does not say what is mapped"
"$RVP" import px4 --help | grep -q "MPC_XY_CRUISE -> WPNAV_SPEED" || fail "help lacks the parameter table"
echo "ok"
