#!/bin/sh
# One command from nothing to identified models: flies the profile set
# (scenarios/profile/profile_set.txt) with `rvplayer fly --profile-trace`, then identifies the quad
# and rover models with `rvplayer sysid` (fit flights for the coefficients, held-out seeds for the
# scores, all flights for E_max). Deterministic: the same tree gives the same model bytes.
#
# usage: scripts/make_models.sh [RVPLAYER] [OUT_DIR]
#   RVPLAYER  the rvplayer binary (default build/host/host_tools/cli/rvplayer)
#   OUT_DIR   where models go (default models/); flights go to OUT_DIR/profiles/
# Writes OUT_DIR/quad.model, quad.model.txt, quad.model.report.txt, quad.model.residuals_*.svg
# and the same for rover.
set -eu
ROOT=$(cd "$(dirname "$0")/.." && pwd)
RVPLAYER=${1:-$ROOT/build/host/host_tools/cli/rvplayer}
OUT=${2:-$ROOT/models}
SET=$ROOT/scenarios/profile/profile_set.txt
mkdir -p "$OUT/profiles"

for vehicle in quad rover; do
  fit=""
  held=""
  while read -r scenario seed role; do
    case "$scenario" in ''|'#'*) continue ;; esac
    case "$scenario" in profile_${vehicle}_*) ;; *) continue ;; esac
    dir=$OUT/profiles/${scenario}_s$seed
    "$RVPLAYER" fly "$ROOT/scenarios/profile/$scenario.txtpb" --seed "$seed" --profile-trace --quiet --out "$dir"
    if [ "$role" = held_out ]; then held="$held --held-out $dir"; else fit="$fit $dir"; fi
  done < "$SET"
  # shellcheck disable=SC2086
  "$RVPLAYER" sysid --vehicle "$vehicle" $fit $held --out "$OUT/$vehicle.model"
done
