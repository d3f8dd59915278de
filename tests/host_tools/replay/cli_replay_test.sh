#!/bin/sh
# The argument checks of `rvplayer replay` and `rvplayer fly --model` that need a real log and
# model (a rover's: 50 Hz, so this stays under a second): a --set-threshold the autopilot would
# refuse, a negative --extra and a model of the other vehicle type are refused with exit status 2 /
# 1 and a message saying why; --sync-every 0 replays without synchronisation, as --no-sync;
# inputs of the wrong kind (a directory, the other vehicle's scenario, an accident.json cut short)
# are named with what was expected; the model's text form is read; diagnose refuses a collision
# without the site's map and an unusable --out before replaying.
# Registered in ctest as host_tools_replay_cli.
# usage: cli_replay_test.sh RVPLAYER SCENARIO_DIR WORK_DIR
set -eu
RVP=$1
SC=$2
WORK=$3
rm -rf "$WORK"
mkdir -p "$WORK"
fail() { echo "FAIL: $*" >&2; exit 1; }

"$RVP" fly "$SC/profile/profile_rover_steps.txtpb" --seed 1 --profile-trace --quiet --out "$WORK/steps" >/dev/null
"$RVP" fly "$SC/profile/profile_rover_turns.txtpb" --seed 2 --profile-trace --quiet --out "$WORK/turns" >/dev/null
"$RVP" sysid --vehicle rover "$WORK/steps" "$WORK/turns" --out "$WORK/rover.model" --quiet >/dev/null
"$RVP" fly "$SC/rover_straight.txtpb" --model "$WORK/rover.model" --quiet --out "$WORK/flight" >/dev/null
LOG=$WORK/flight/onboard.rvlog
[ -s "$LOG" ] || fail "fly --model wrote no onboard.rvlog"

# expect_status NAME STATUS TEXT CMD...: CMD exits STATUS and says TEXT on stderr.
expect_status() {
  name=$1 want=$2 text=$3
  shift 3
  set +e
  "$@" > "$WORK/$name.out" 2> "$WORK/$name.err"
  rc=$?
  set -e
  [ "$rc" -eq "$want" ] || fail "$name: exit status $rc, expected $want: $(cat "$WORK/$name.err")"
  grep -qF -- "$text" "$WORK/$name.err" || fail "$name: stderr lacks '$text': $(cat "$WORK/$name.err")"
}
expect_status unknown_threshold 2 "--set-threshold NOPE: not a parameter of the rover" \
  "$RVP" replay "$LOG" --model "$WORK/rover.model" --set-threshold NOPE=1 --out "$WORK/r1"
expect_status threshold_range 2 "--set-threshold CRASH_ANGLE=400: outside its range [0, 180] deg" \
  "$RVP" replay "$LOG" --model "$WORK/rover.model" --set-threshold CRASH_ANGLE=400 --out "$WORK/r2"
expect_status copter_threshold 2 "--set-threshold FS_CRASH_ANGLE: not a parameter of the rover" \
  "$RVP" replay "$LOG" --model "$WORK/rover.model" --set-threshold FS_CRASH_ANGLE=45 --out "$WORK/r3"
expect_status negative_extra 2 "--extra needs seconds >= 0, got '-5'" \
  "$RVP" replay "$LOG" --model "$WORK/rover.model" --extra -5 --out "$WORK/r4"
expect_status quad_scenario 1 "is a rover model, the scenario flies a quad" \
  "$RVP" fly "$SC/quad_straight.txtpb" --model "$WORK/rover.model" --out "$WORK/f2"
[ ! -e "$WORK/f2/truth.csv" ] || fail "fly with the wrong model wrote a flight"

# A threshold the rover has, in range, is taken.
"$RVP" replay "$LOG" --model "$WORK/rover.model" --set-threshold CRASH_ANGLE=40 --out "$WORK/r5" > "$WORK/r5.out"
grep -qF "threshold{CRASH_ANGLE=40}" "$WORK/r5.out" || fail "CRASH_ANGLE=40 not in the policy: $(cat "$WORK/r5.out")"
# --sync-every 0 is no synchronisation: the same policy, and the same trace, as --no-sync.
"$RVP" replay "$LOG" --model "$WORK/rover.model" --sync-every 0 --out "$WORK/s0" > "$WORK/s0.out"
"$RVP" replay "$LOG" --model "$WORK/rover.model" --no-sync --out "$WORK/ns" > "$WORK/ns.out"
grep -qF "replay [sync=off]" "$WORK/s0.out" || fail "--sync-every 0 is not sync=off: $(cat "$WORK/s0.out")"
cmp -s "$WORK/s0/replay.csv" "$WORK/ns/replay.csv" || fail "--sync-every 0 and --no-sync replay differently"

# Inputs that are not what they should be are named with what was expected: a directory for a
# log (the stream library said "basic_filebuf::underflow error", naming no file), the scenario
# of the other vehicle, an accident.json cut short (it read as "nothing recorded").
expect_status log_is_dir 1 "$WORK: is a directory, expected an on-board log" "$RVP" log dump "$WORK"
expect_status model_is_dir 1 "$WORK: is a directory, expected a model file" \
  "$RVP" replay "$LOG" --model "$WORK" --out "$WORK/r6"
expect_status other_vehicle_site 1 "a quad scenario, but $LOG is a rover log" \
  "$RVP" replay "$LOG" --model "$WORK/rover.model" --scenario "$SC/quad_straight.txtpb" --out "$WORK/r7"
head -c 60 "$WORK/flight/accident.json" > "$WORK/cut.json"
expect_status cut_accident 1 "$WORK/cut.json: not a complete JSON object" \
  "$RVP" replay "$LOG" --model "$WORK/rover.model" --accident "$WORK/cut.json" --out "$WORK/r8"
# The text form sysid writes next to the model (FILE.txt) is a model too.
"$RVP" replay "$LOG" --model "$WORK/rover.model.txt" --out "$WORK/r9" > "$WORK/r9.out" \
  || fail "the model's text form was refused: $(cat "$WORK/r9.out")"

# A damaged sector inside the flight is reported (exit 1, a line on stderr), not passed over as a
# clean log with fewer records.
cp "$LOG" "$WORK/damaged.rvlog"
byte=$(od -An -tu1 -j5000 -N1 "$LOG" | tr -d ' ')
printf "\\$(printf %o $(( (byte + 1) % 256 )))" | dd of="$WORK/damaged.rvlog" bs=1 seek=5000 conv=notrunc 2>/dev/null
cmp -s "$LOG" "$WORK/damaged.rvlog" && fail "the byte at 5000 was not changed"
expect_status damaged_log 1 "damaged.rvlog is damaged" "$RVP" log stats "$WORK/damaged.rvlog"
"$RVP" log stats "$LOG" > "$WORK/clean_stats.out" 2>&1 || fail "the undamaged log is called damaged: $(cat "$WORK/clean_stats.out")"

# diagnose: a collision with a person needs the site's map (without it the replay never meets
# the person and the verdict blamed the wind), and an --out that cannot be a directory is
# refused before the replays, not after.
"$RVP" fly "$SC/attacks/c01_rover_crash_check.txtpb" --model "$WORK/rover.model" --quiet --out "$WORK/c01" >/dev/null
grep -q '"kind": "collision"' "$WORK/c01/accident.json" || fail "c01 flown without its collision"
expect_status no_site_map 1 "give --scenario FILE" \
  "$RVP" diagnose "$WORK/c01/onboard.rvlog" --model "$WORK/rover.model" --out "$WORK/d1"
: > "$WORK/not_a_dir"
expect_status out_is_file 1 "--out $WORK/not_a_dir: cannot create the report directory" \
  "$RVP" diagnose "$WORK/c01/onboard.rvlog" --model "$WORK/rover.model" \
  --scenario "$SC/attacks/c01_rover_crash_check.txtpb" --out "$WORK/not_a_dir"
grep -q "replays" "$WORK/out_is_file.err" && fail "diagnose ran its replays before refusing --out"
echo "cli_replay_test: ok"
