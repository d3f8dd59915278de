#!/bin/sh
# End-to-end check of the CLI path of issue 4 on a small rover profile set (rover flights are 50 Hz,
# so this stays a few seconds): `rvplayer fly --profile-trace` -> `rvplayer sysid` (twice: the
# model bytes must be identical; the held-out linear-acceleration R2 in its report must meet the
# issue's 0.95) -> `rvplayer profile` on the written model (binary and text form give the same
# metrics) -> a corrupt profile and a too-short profile must each fail with exit status 1, a
# clear message, and no model written. Registered in ctest as host_tools_sysid_cli.
# usage: cli_sysid_test.sh RVPLAYER SCENARIO_DIR WORK_DIR
set -eu
RVP=$1
SC=$2/profile
WORK=$3
rm -rf "$WORK"
mkdir -p "$WORK"
fail() { echo "FAIL: $*" >&2; exit 1; }

"$RVP" fly "$SC/profile_rover_steps.txtpb" --seed 1 --profile-trace --quiet --out "$WORK/steps1" >/dev/null
"$RVP" fly "$SC/profile_rover_turns.txtpb" --seed 2 --profile-trace --quiet --out "$WORK/turns2" >/dev/null
"$RVP" fly "$SC/profile_rover_turns.txtpb" --seed 101 --profile-trace --quiet --out "$WORK/turns101" >/dev/null
[ -s "$WORK/steps1/profile.csv" ] || fail "fly --profile-trace wrote no profile.csv"

"$RVP" sysid --vehicle rover "$WORK/steps1" "$WORK/turns2" --held-out "$WORK/turns101" \
  --out "$WORK/a/rover.model" --quiet >/dev/null || fail "sysid exited $?"
"$RVP" sysid --vehicle rover "$WORK/steps1" "$WORK/turns2" --held-out "$WORK/turns101" \
  --out "$WORK/b/rover.model" --quiet >/dev/null || fail "second sysid exited $?"
for f in rover.model rover.model.txt rover.model.report.txt; do
  [ -s "$WORK/a/$f" ] || fail "sysid did not write $f"
done
ls "$WORK/a/"rover.model.residuals_*.svg >/dev/null 2>&1 || fail "sysid wrote no residual plot"
cmp -s "$WORK/a/rover.model" "$WORK/b/rover.model" || fail "sysid is not deterministic (binary model differs)"
cmp -s "$WORK/a/rover.model.txt" "$WORK/b/rover.model.txt" || fail "sysid is not deterministic (text model differs)"
grep -q "steer_yaw_accel_radps2" "$WORK/a/rover.model.txt" || fail "text model lacks the rover coefficients"
# A good model: the held-out derivative R2 of the linear accelerations (report rows "vel_n",
# "vel_e", column deriv_R2) at least 0.95.
for state in vel_n vel_e; do
  r2=$(awk -v s="$state" '$1 == s { print $2; exit }' "$WORK/a/rover.model.report.txt")
  [ -n "$r2" ] || fail "report has no $state row"
  awk -v r="$r2" 'BEGIN { exit !(r >= 0.95) }' || fail "held-out $state R2 $r2 < 0.95"
done

"$RVP" profile --model "$WORK/a/rover.model" "$WORK/turns101" > "$WORK/profile_bin.txt" || fail "profile (binary model) exited $?"
"$RVP" profile --model "$WORK/a/rover.model.txt" "$WORK/turns101" > "$WORK/profile_txt.txt" || fail "profile (text model) exited $?"
grep -q "rate_r" "$WORK/profile_bin.txt" || fail "profile report lacks the yaw-rate row"
# Same metrics from either form (the "wrote <plot>" lines name the model file, so they differ).
grep -v '^wrote ' "$WORK/profile_bin.txt" > "$WORK/profile_bin.metrics"
grep -v '^wrote ' "$WORK/profile_txt.txt" > "$WORK/profile_txt.metrics"
cmp -s "$WORK/profile_bin.metrics" "$WORK/profile_txt.metrics" || fail "binary and text model give different profile reports"

# expect_rejected NAME DIR EXPECTED_ERROR_TEXT: sysid on DIR exits 1, says EXPECTED_ERROR_TEXT on
# stderr and writes no model.
expect_rejected() {
  set +e
  "$RVP" sysid --vehicle rover "$2" --out "$WORK/$1.model" --quiet 2> "$WORK/$1.err" >/dev/null
  rc=$?
  set -e
  [ "$rc" -eq 1 ] || fail "$1 profile: exit status $rc, expected 1"
  grep -q "$3" "$WORK/$1.err" || fail "$1 profile: error lacks '$3': $(cat "$WORK/$1.err")"
  [ ! -e "$WORK/$1.model" ] || fail "$1 profile: a model was written"
}
# A corrupt profile: a number replaced by garbage in the middle of the file; the error names it.
mkdir -p "$WORK/corrupt"
awk 'NR == 400 { sub(/[0-9.-]+,/, "x1y,") } { print }' "$WORK/steps1/profile.csv" > "$WORK/corrupt/profile.csv"
expect_rejected corrupt "$WORK/corrupt" "corrupt/profile.csv"
# A too-short profile: the header lines and the first 100 ticks (2 s, disarmed) of a good one.
mkdir -p "$WORK/short"
head -n 102 "$WORK/steps1/profile.csv" > "$WORK/short/profile.csv"
expect_rejected too-short "$WORK/short" "profile too short"
# --plots under a directory that does not exist yet: created; under a file: refused before the
# scoring, saying why (it printed the scores, then "write failed").
"$RVP" profile --model "$WORK/a/rover.model" "$WORK/turns101" --plots "$WORK/new/dir/p" > "$WORK/plots.txt" \
  || fail "profile --plots into a new directory exited $?"
ls "$WORK/new/dir/"p_*.svg >/dev/null 2>&1 || fail "no plot written under the new directory"
: > "$WORK/a_file"
set +e
"$RVP" profile --model "$WORK/a/rover.model" "$WORK/turns101" --plots "$WORK/a_file/p" > "$WORK/plots_bad.out" 2> "$WORK/plots_bad.err"
rc=$?
set -e
[ "$rc" -eq 1 ] || fail "--plots under a file: exit $rc, expected 1"
grep -q "cannot create $WORK/a_file" "$WORK/plots_bad.err" || fail "--plots under a file: $(cat "$WORK/plots_bad.err")"
[ ! -s "$WORK/plots_bad.out" ] || fail "--plots under a file: scores printed before the refusal"
echo "cli_sysid_test: ok"
