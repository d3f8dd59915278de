#!/bin/sh
# A small identified model for the importer CLI tests: two short profile flights of VEHICLE
# (steps seed 1, turns seed 2) and `rvplayer sysid` on them, written to OUT_MODEL. Exits 1 with a
# FAIL line if sysid fails. Not a model for figures: scripts/make_models.sh makes those.
# usage: quick_model.sh RVPLAYER SCENARIO_DIR VEHICLE WORK_DIR OUT_MODEL
set -eu
RVP=$1 SC=$2 VEHICLE=$3 WORK=$4 OUT=$5
"$RVP" fly "$SC/profile/profile_${VEHICLE}_steps.txtpb" --seed 1 --profile-trace --quiet --out "$WORK/steps1" >/dev/null
"$RVP" fly "$SC/profile/profile_${VEHICLE}_turns.txtpb" --seed 2 --profile-trace --quiet --out "$WORK/turns2" >/dev/null
"$RVP" sysid --vehicle "$VEHICLE" "$WORK/steps1" "$WORK/turns2" --out "$OUT" --quiet >/dev/null \
  || { echo "FAIL: sysid exited $?" >&2; exit 1; }
