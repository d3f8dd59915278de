#!/bin/sh
# Benchmark of the on-board logger on the Cortex-M4F image (issue 5): per-tick cost of
# AdaptiveLogger::tick in the SysTick ISR during HIL playback of a real flight, and the logger's
# static RAM from the image's symbols. Method: platform/stm32/firmware/README.md.
#   usage: bench_m4_logger.sh RVPLAYER HIL_FIRMWARE_M4.elf [SCENARIO]
#   (SCENARIO default: scenarios/motivating_example.txtpb; the model is identified first from
#   scenarios/profile/profile_quad_steps.txtpb with rvplayer sysid)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root="$here/../../.."
abs() { echo "$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"; }
rvplayer=$(abs "$1"); elf=$(abs "$2"); scenario=$(abs "${3:-$root/scenarios/motivating_example.txtpb}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$rvplayer" fly "$root/scenarios/profile/profile_quad_steps.txtpb" --profile-trace --quiet --out "$work/profile" > /dev/null
"$rvplayer" sysid --vehicle quad "$work/profile" --quiet --out "$work/quad.model" > /dev/null
"$rvplayer" fly "$scenario" --model "$work/quad.model" --quiet --out "$work/fly"
cd "$work/fly"
# Under -icount shift=0 one instruction advances the virtual clock by 1 ns; SysTick counts the
# 25 MHz processor clock, so one SysTick count = 40 instructions. Deterministic: one run suffices.
RVP_M4_QEMU_ARGS="-icount shift=0,sleep=off" "$root/platform/stm32/qemu/run-m4.sh" "$elf" > m4.out
cat m4.out
awk '/_clocks/ { printf "%s instructions/tick: mean %d max %d (SysTick counts x 40)\n", $1, $3 * 40, $5 * 40 }' m4.out
# Static RAM of the logger's own objects: sizeof() as compiled for the M4, printed by the image
# (the pipeline is one static object, so the symbol table shows only its total).
awk '/^logger_ram_bytes/ { t = 0; for (i = 2; i < NF; i += 2) { printf "  %-14s %6d B\n", $i, $(i + 1); t += $(i + 1) }
                           printf "logger static RAM: %d B (%.2f KiB)\n", t, t / 1024 }' m4.out
