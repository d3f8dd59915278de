#!/bin/sh
# The whole test suite, as CI runs it: installs what is missing (scripts/bootstrap.sh), builds the
# host preset (which also builds the cortex-m4 and cortex-a7 trees) and runs every test, including
# the cross-target ones under qemu-arm / qemu-system-arm; then the ASan+UBSan preset.
set -eu
cd "$(dirname "$0")/.."
scripts/bootstrap.sh
JOBS=$(nproc 2>/dev/null || echo 2)

cmake --preset host
cmake --build --preset host -j "$JOBS"
ctest --preset host -j "$JOBS"

cmake --preset host-asan
cmake --build --preset host-asan -j "$JOBS"
ctest --preset host-asan -j "$JOBS"
echo "test.sh: all presets passed"
