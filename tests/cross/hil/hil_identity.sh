#!/bin/sh
# HIL bit-identity (issue 5): one recorded flight, three on-board logs that must be the same bytes.
#   1. rvplayer fly SCENARIO --model M  -> sensors.bin, hil_inputs.bin, onboard.rvlog (x86-64,
#      the logger riding the simulated flight)
#   2. the M4 image under qemu-system-arm (SysTick ISR + thread-mode writer, semihosting files)
#   3. the Cortex-A7 firmware build under qemu-arm (SCHED_FIFO control thread + lockstep writer)
#   4. the same Linux firmware source natively on x86-64
# replay the flight's inputs and write their own onboard.rvlog; all must cmp equal to (1).
# The model comes from system identification of a short profile flight (rvplayer sysid), never
# from the plant.
#   usage: hil_identity.sh RVPLAYER HOST_FW A7_FW M4_ELF SCENARIO PROFILE_SCENARIO
set -u
abs() { echo "$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"; }
rvplayer=$(abs "$1"); host_fw=$(abs "$2"); a7_fw=$(abs "$3"); m4_elf=$(abs "$4"); scenario=$(abs "$5"); profile=$(abs "$6")
here=$(cd "$(dirname "$0")" && pwd)
run_m4="$here/../../../platform/stm32/qemu/run-m4.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

step() {  # name, command...: runs it, shows its output on failure
  name=$1; shift
  "$@" > "$work/$name.out" 2>&1
  rc=$?
  if [ "$rc" -ne 0 ]; then
    echo "FAIL: $name (exit $rc): $*"; tail -20 "$work/$name.out"; exit 1
  fi
}

step profile "$rvplayer" fly "$profile" --profile-trace --quiet --out "$work/profile"
step sysid "$rvplayer" sysid --vehicle quad "$work/profile" --quiet --out "$work/quad.model"
step fly "$rvplayer" fly "$scenario" --model "$work/quad.model" --quiet --out "$work/fly"
for f in sensors.bin hil_inputs.bin onboard.rvlog; do
  [ -s "$work/fly/$f" ] || { echo "FAIL: rvplayer fly wrote no $f"; exit 1; }
done
for t in m4 a7 x86; do
  mkdir "$work/$t"
  cp "$work/fly/sensors.bin" "$work/fly/hil_inputs.bin" "$work/$t/"
done
# -icount: the virtual clock counts instructions and idles at once (fast, and the SysTick
# deltas the image prints are instruction counts / 40).
( cd "$work/m4" && RVP_M4_QEMU_ARGS="-icount shift=0,sleep=off" step m4 "$run_m4" "$m4_elf" ) || exit 1
step a7 qemu-arm -L /usr/arm-linux-gnueabihf "$a7_fw" --in "$work/a7" --period-us 0
step x86 "$host_fw" --in "$work/x86" --period-us 0
cat "$work/m4.out" "$work/a7.out" "$work/x86.out"

status=0
for t in m4 a7 x86; do
  if cmp "$work/fly/onboard.rvlog" "$work/$t/onboard.rvlog"; then
    echo "identical: rvplayer fly vs $t ($(wc -c < "$work/$t/onboard.rvlog") bytes)"
  else
    echo "FAIL: onboard.rvlog of $t differs from rvplayer fly's"; status=1
  fi
done
[ "$status" -eq 0 ] && echo "OK: on-board log byte-identical on x86-64 (rvplayer fly), cortex-m4, cortex-a7, x86-64 firmware"
exit "$status"
