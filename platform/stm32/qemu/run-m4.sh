#!/bin/sh
# Runs a Cortex-M4F ELF on QEMU's mps2-an386 with semihosting: the image's stdout is this script's
# stdout, host file I/O is relative to the current directory, and the image's exit code (from
# main's return or a fault code 0xF0-0xF2, see platform/stm32) is this script's exit status.
#   usage: run-m4.sh IMAGE.elf [ARG...]
#   env:   RVP_M4_TIMEOUT (seconds, default 300)
#          RVP_M4_MACHINE (default mps2-an386; netduinoplus2 = an STM32F405 with the STM32F4
#          memory map, which runs images linked for boards/stm32f427 as long as they fit 1 MiB
#          flash / 192 KiB SRAM)
#          RVP_M4_QEMU_ARGS (extra qemu-system-arm options, word-split; e.g. "-icount shift=0,sleep=off"
#          makes the virtual clock count instructions — one per ns at shift 0 — and run as fast
#          as the host can, which the HIL benchmarks and tests use)
set -eu
elf=$1; shift
args="arg=$(basename "$elf")"
for a in "$@"; do args="$args,arg=$a"; done
exec timeout "${RVP_M4_TIMEOUT:-300}" qemu-system-arm -M "${RVP_M4_MACHINE:-mps2-an386}" -nographic \
  -monitor none -serial none -chardev stdio,id=shc -semihosting-config enable=on,target=native,chardev=shc,$args \
  ${RVP_M4_QEMU_ARGS:-} -kernel "$elf" < /dev/null
