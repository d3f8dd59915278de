#!/bin/sh
# Runs one program built for x86-64, Cortex-A7 (qemu-arm) and Cortex-M4F (qemu-system-arm) and
# compares their standard output byte for byte.
#   usage: compare_outputs.sh [--expect-differ] HOST_EXE A7_EXE M4_ELF [ARG...]
# Default: passes iff all three exit 0 and print identical output; prints lines tagged `digest`
# side by side. --expect-differ (negative controls): passes iff all three exit 0 and at least two
# outputs differ, and says which targets diverged.
set -u
expect_differ=0
if [ "${1:-}" = "--expect-differ" ]; then expect_differ=1; shift; fi
host_exe=$1; a7_exe=$2; m4_elf=$3; shift 3
here=$(cd "$(dirname "$0")" && pwd)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

run() {  # name, command...
  name=$1; shift
  if ! "$@" > "$out/$name.txt" 2> "$out/$name.err"; then
    echo "FAIL: $name run failed (exit $?): $*"; cat "$out/$name.err"; tail -5 "$out/$name.txt"
    exit 1
  fi
}
run x86-64 "$host_exe" "$@"
run cortex-a7 qemu-arm -L /usr/arm-linux-gnueabihf "$a7_exe" "$@"
run cortex-m4 "$here/../../platform/stm32/qemu/run-m4.sh" "$m4_elf" "$@"

printf '%-10s %s\n' target "digest lines"
for t in x86-64 cortex-a7 cortex-m4; do
  printf '%-10s %s\n' "$t" "$(grep '^digest' "$out/$t.txt" | tr '\n' ' ')"
done

differ=""
cmp -s "$out/x86-64.txt" "$out/cortex-a7.txt" || differ="$differ x86-64/cortex-a7"
cmp -s "$out/x86-64.txt" "$out/cortex-m4.txt" || differ="$differ x86-64/cortex-m4"
cmp -s "$out/cortex-a7.txt" "$out/cortex-m4.txt" || differ="$differ cortex-a7/cortex-m4"

if [ "$expect_differ" -eq 1 ]; then
  if [ -z "$differ" ]; then echo "FAIL: negative control gave identical output on all targets"; exit 1; fi
  echo "OK: negative control diverged:$differ"
  exit 0
fi
if [ -n "$differ" ]; then
  echo "FAIL: outputs differ:$differ"
  diff "$out/x86-64.txt" "$out/cortex-m4.txt" | head -20
  diff "$out/x86-64.txt" "$out/cortex-a7.txt" | head -20
  exit 1
fi
echo "OK: identical on x86-64, cortex-a7, cortex-m4 ($(wc -c < "$out/x86-64.txt") bytes)"
