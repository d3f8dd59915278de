#!/bin/sh
# The main job, end to end, as far as the project goes today: build the x86-64, Cortex-A7 and
# Cortex-M4F targets from one tree and prove that core/'s model arithmetic is bit-identical on all
# three (golden-vector digests side by side).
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
