#!/bin/sh
# The CLI path of `rvplayer eval attacks` (issue 7's Table VIII) on a two-case rover suite, which
# stays a few seconds (rover flights are 50 Hz): a rover model identified from short profile
# flights, the suite c01 + p02 copied from scenarios/attacks, and the table must score both
# cases as true positives with no false positive or negative, for RVPlayer and with MAYDAY's
# row present; a missing or empty suite directory must fail with exit status 1 and say why; an
# unknown or missing benchmark name is a usage error naming every benchmark; log-size's
# --oracle-state bound logs fewer samples than the estimate. The benchmarks' inputs: run from
# another directory they find the built-in scenarios, and a missing scenario directory is an
# error (exit 1) naming it and --scenarios, not an abort from a worker thread; a model of the
# other vehicle is refused (exit 1) naming the file; --runs 0, --threads 0 and negative winds are
# usage errors (exit 2). Cases that would fly long on the old code point --scenarios at a missing
# directory, so they stay fast whichever check fires.
# Registered in ctest as host_tools_eval_attacks_cli.
# usage: cli_eval_attacks_test.sh RVPLAYER SCENARIO_DIR WORK_DIR
set -eu
RVP=$1
SC=$2
WORK=$3
rm -rf "$WORK"
mkdir -p "$WORK/suite" "$WORK/empty" "$WORK/elsewhere" "$WORK/quad"
fail() { echo "FAIL: $*" >&2; exit 1; }

"$RVP" fly "$SC/profile/profile_rover_steps.txtpb" --seed 1 --profile-trace --quiet --out "$WORK/steps1" >/dev/null
"$RVP" fly "$SC/profile/profile_rover_turns.txtpb" --seed 2 --profile-trace --quiet --out "$WORK/turns2" >/dev/null
"$RVP" sysid --vehicle rover "$WORK/steps1" "$WORK/turns2" --out "$WORK/rover.model" --quiet >/dev/null \
  || fail "sysid exited $?"
sh "$(dirname "$0")/../importers/quick_model.sh" "$RVP" "$SC" quad "$WORK/quad" "$WORK/quad.model"
cp "$SC/attacks/c01_rover_crash_check.txtpb" "$SC/attacks/p02_rover_zigzag_l1_period.txtpb" "$WORK/suite/"

# The suite has no quad case: the quad model is loaded (and checked to be a quad's), unused.
"$RVP" eval attacks --suite "$WORK/suite" --quad-model "$WORK/quad.model" --rover-model "$WORK/rover.model" \
  > "$WORK/table.txt" 2>&1 || { cat "$WORK/table.txt"; fail "eval attacks exited $?"; }
row() { awk -v k="$1" -v m="$2" '$1 == k && $2 == m { print $3, $4, $5, $6; exit }' "$WORK/table.txt"; }
[ "$(row p RVPlayer)" = "1 1 0 0" ] || { cat "$WORK/table.txt"; fail "tampering row is '$(row p RVPlayer)', want 1 case, TP 1"; }
[ "$(row c RVPlayer)" = "1 1 0 0" ] || { cat "$WORK/table.txt"; fail "defective-check row is '$(row c RVPlayer)'"; }
grep -q "^p02_rover_zigzag_l1_period .*NAVL1_PERIOD" "$WORK/table.txt" || fail "p02's verdict does not name NAVL1_PERIOD"
grep -q "^p  *MAYDAY " "$WORK/table.txt" || fail "no MAYDAY row for tampering"
grep -q "^c  *SS  *X" "$WORK/table.txt" || fail "SS must say it cannot analyse defective checks"

for bad in "$WORK/nonexistent" "$WORK/empty"; do
  set +e
  "$RVP" eval attacks --suite "$bad" --quad-model "$WORK/quad.model" --rover-model "$WORK/rover.model" \
    > "$WORK/err.txt" 2>&1
  rc=$?
  set -e
  [ "$rc" -eq 1 ] || fail "suite $bad: exit $rc, want 1"
  grep -q "suite '$bad'" "$WORK/err.txt" || fail "suite $bad: the message does not name the suite: $(cat "$WORK/err.txt")"
done

# log-size --oracle-state hands the logger the ground-truth state: with no estimator noise left in
# what the shadow model is compared with, the rover must log fewer disturbance samples per second
# than on its estimate (the flag must reach the logger, not only the table).
dist_per_s() {
  "$RVP" eval log-size --model "$WORK/rover.model" --runs 1 --wind 0 $1 "$SC/rover_straight.txtpb" \
    > "$WORK/size.txt" 2>&1 || { cat "$WORK/size.txt"; fail "eval log-size $1 exited $?"; }
  awk '$1 == "rover_straight" { print $9; exit }' "$WORK/size.txt"
}
est=$(dist_per_s "")
oracle=$(dist_per_s --oracle-state)
[ -n "$est" ] && [ -n "$oracle" ] || fail "log-size printed no rover_straight row"
awk -v e="$est" -v o="$oracle" 'BEGIN { exit !(o < 0.5 * e) }' \
  || fail "log-size --oracle-state: $oracle samples/s, on the estimate $est: want fewer than half"

# A wrong or missing benchmark name is a usage error (exit 2) that lists every benchmark there is.
for args in "nosuch" ""; do
  set +e
  "$RVP" eval $args > "$WORK/err.txt" 2>&1
  rc=$?
  set -e
  [ "$rc" -eq 2 ] || fail "eval '$args': exit $rc, want 2"
  for b in sim-speed log-size attacks replay-accuracy replay-fidelity replay-speed; do
    grep -q "$b" "$WORK/err.txt" || fail "eval '$args': the message does not list $b: $(cat "$WORK/err.txt")"
  done
done

# expect RC PATTERN CMD...: CMD (run in $WORK/elsewhere, so nothing resolves against the source
# tree by accident) exits RC and prints a line matching PATTERN (grep -E).
expect() {
  want=$1 pattern=$2
  shift 2
  set +e
  (cd "$WORK/elsewhere" && "$@") > "$WORK/err.txt" 2>&1
  rc=$?
  set -e
  [ "$rc" -eq "$want" ] || { cat "$WORK/err.txt"; fail "'$*': exit $rc, want $want"; }
  grep -Eq -- "$pattern" "$WORK/err.txt" || fail "'$*': no line matches '$pattern': $(cat "$WORK/err.txt")"
}
Q=$WORK/quad.model
RO=$WORK/rover.model
NOSC=$WORK/nonexistent

# The default scenario directory does not depend on the working directory.
expect 0 "^replay-speed median" "$RVP" eval replay-speed --quad-model "$Q" --runs 1
# A missing directory, or one without the scenario, is an error naming both and the option (with
# two threads the old code aborted, the exception escaping a worker).
expect 1 "scenario directory '$NOSC' not found \(--scenarios DIR" \
  "$RVP" eval replay-accuracy --quad-model "$Q" --rover-model "$RO" --threads 2 --scenarios "$NOSC"
expect 1 "scenario directory '$WORK/suite' holds no quad_square.txtpb \(--scenarios DIR" \
  "$RVP" eval replay-accuracy --quad-model "$Q" --rover-model "$RO" --threads 2 --scenarios "$WORK/suite"
expect 1 "scenario directory '$NOSC' not found" "$RVP" eval replay-fidelity --quad-model "$Q" --scenarios "$NOSC"

# A model of the other vehicle is refused, naming the file, what it is and what was expected.
expect 1 "--quad-model $RO is a rover model, expected a quad model" \
  "$RVP" eval attacks --suite "$WORK/suite" --quad-model "$RO" --rover-model "$Q"
expect 1 "--rover-model $Q is a quad model, expected a rover model" \
  "$RVP" eval replay-accuracy --quad-model "$Q" --rover-model "$Q" --scenarios "$NOSC"
expect 1 "--quad-model $RO is a rover model" "$RVP" eval replay-fidelity --quad-model "$RO" --scenarios "$NOSC"
expect 1 "--quad-model $RO is a rover model" "$RVP" eval replay-speed --quad-model "$RO" --scenarios "$NOSC"
expect 1 "$Q is a quad model, the scenario $SC/rover_straight.txtpb flies a rover" \
  "$RVP" log size-bench --model "$Q" --runs 1 "$SC/rover_straight.txtpb"

# Values with no meaning are usage errors that say what is expected.
expect 2 "--runs: expected an integer >= 1, got '0'" "$RVP" eval sim-speed --runs 0
expect 2 "--runs: expected an integer >= 1, got '0'" \
  "$RVP" log size-bench --model "$RO" --runs 0 "$SC/rover_straight.txtpb"
expect 2 "--runs: expected an integer >= 1, got '0'" \
  "$RVP" eval log-size --model "$RO" --runs 0 "$SC/rover_straight.txtpb"
expect 2 "--runs: expected an integer >= 1, got '0'" "$RVP" eval replay-speed --quad-model "$Q" --runs 0
expect 2 "--wind: expected a wind speed >= 0 m/s, got '-4'" \
  "$RVP" log size-bench --model "$RO" --runs 1 --wind -4 "$SC/rover_straight.txtpb"
expect 2 "--threads: expected an integer >= 1, got '0'" \
  "$RVP" eval replay-accuracy --quad-model "$Q" --rover-model "$RO" --threads 0 --scenarios "$NOSC"
expect 2 "--winds: expected a wind speed >= 0 m/s, got '-4'" \
  "$RVP" eval replay-accuracy --quad-model "$Q" --rover-model "$RO" --winds 4,-4 --scenarios "$NOSC"
expect 2 "--threads: expected an integer >= 1, got '0'" \
  "$RVP" diagnose "$WORK/none.rvlog" --model "$RO" --out "$WORK/diag" --threads 0
echo "eval attacks CLI: ok"
