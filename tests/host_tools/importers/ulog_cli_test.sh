#!/bin/sh
# The CLI path of `rvplayer import px4`: a quad model identified from two profile flights; the
# importer test's fixture writer leaves quad_square.ulg (a field-simulator flight written as a PX4
# ULog); the import must exit 0, write onboard.rvlog (readable by `rvplayer log stats`, every
# imported event in it) and an import report naming topics, unmapped parameters and warnings; a
# torn copy imports with the tear reported; a file that is not a ULog exits 1 naming file and
# offset, nothing written; usage errors exit 2; --help says what is mapped from which topic.
# A copy with damaged timestamps (quad_square_damaged.ulg, also left by the fixture writer)
# imports with its own span and the damage counted, and `rvplayer replay` takes it. The fixture
# says it is a multicopter (SYS_AUTOSTART 4001): imported with --rover and a rover model it is
# refused, naming both, unless --ignore-log-vehicle, which the report then records.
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
RVP_ULOG_SEED_DIR="$WORK/ulg" "$IMPORT_TEST" --gtest_filter='*ImportsOntoItsOwnTicks*:*DamagedTimestampsCost*' \
  >/dev/null || fail "fixture writer exited $?"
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

DMG="$WORK/ulg/quad_square_damaged.ulg"
[ -s "$DMG" ] || fail "no fixture $DMG"
"$RVP" import px4 "$DMG" --model "$WORK/quad.model" --out "$WORK/dmg" > "$WORK/dmg.txt" || fail "damaged import exited $?"
# The old summary said "(-2147483648 s at 400 Hz)": the span of a damaged time, cast to an int.
grep -Eq "^imported .*: quad, [0-9]* topics, [0-9]* ticks \([0-9]{1,3} s at 400 Hz\)" "$WORK/dmg.txt" \
  || fail "damaged summary: $(cat "$WORK/dmg.txt")"
grep -q "4 samples had a timestamp off their topic's timeline" "$WORK/dmg/import_report.txt" || fail "damage not counted"
"$RVP" replay "$WORK/dmg/onboard.rvlog" --model "$WORK/quad.model" --out "$WORK/dmg_replay" > "$WORK/dmg_replay.txt" 2>&1 \
  || fail "replay of the damaged import exited $?: $(cat "$WORK/dmg_replay.txt")"

mkdir -p "$WORK/rover"
sh "$(dirname "$0")/quick_model.sh" "$RVP" "$SC" rover "$WORK/rover" "$WORK/rover.model"
set +e
"$RVP" import px4 "$ULG" --model "$WORK/rover.model" --rover --out "$WORK/as_rover" 2> "$WORK/err3.txt"
rc=$?
set -e
[ "$rc" = 1 ] || fail "a multicopter log imported as a rover: exit $rc, want 1"
grep -q "the log says it is a multicopter (SYS_AUTOSTART 4001, a multicopter airframe), not a rover as --rover asks" \
  "$WORK/err3.txt" || fail "message: $(cat "$WORK/err3.txt")"
grep -q -- "--ignore-log-vehicle imports it anyway" "$WORK/err3.txt" || fail "no override named: $(cat "$WORK/err3.txt")"
[ ! -e "$WORK/as_rover/onboard.rvlog" ] || fail "a log was written for a refused import"
"$RVP" import px4 "$ULG" --model "$WORK/rover.model" --rover --ignore-log-vehicle --out "$WORK/as_rover" > /dev/null \
  || fail "import with --ignore-log-vehicle exited $?"
grep -q -- "--ignore-log-vehicle: imported although the log says it is a multicopter" "$WORK/as_rover/import_report.txt" \
  || fail "the override is not in the report"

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
"$RVP" import px4 --help | grep -q -- "--ignore-log-vehicle imports it anyway" || fail "help lacks the override"
echo "ok"
