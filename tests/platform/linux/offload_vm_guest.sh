#!/bin/bash
# Runs INSIDE the SocketCAN test VM (scripts/vm_can.sh; ctest offload_socketcan_vm): a vehicle
# (offload_server_linux, the x86-64 build and, if given, the Cortex-A7 build under qemu-arm)
# serves a log medium on vcan0 and `rvplayer offload pull` copies it: once interrupted half-way
# and resumed, once from scratch. The pulled images must equal the medium byte for byte.
# Usage: offload_vm_guest.sh RVPLAYER SERVER_X86 [SERVER_A7]
set -euo pipefail
RVPLAYER=$1
SERVER_X86=$2
SERVER_A7=${3:-}
W=$(mktemp -d /tmp/offload.XXXXXX)
MEDIUM=$W/vehicle.img
# A medium that is not all zeros or a repeating pattern: 1,000 sectors (0.5 MiB) of random bytes.
head -c $((1000 * 512)) /dev/urandom > "$MEDIUM"

pull_and_compare() {  # pull_and_compare LABEL NODE SERVER_COMMAND...
  local label=$1 node=$2
  shift 2
  local server
  "$@" "$MEDIUM" vcan0 "$node" 30 > "$W/server_$label.txt" 2>&1 &
  server=$!
  sleep 0.5
  # Interrupt the first pull (Ctrl-C) once it holds 200 sectors, then resume it with the same command.
  local out=$W/pulled_$label.img kept=0 pull waited=0
  "$RVPLAYER" offload pull --iface vcan0 --node "$node" --out "$out" --quiet &
  pull=$!
  while [ "$kept" -lt 200 ]; do
    sleep 0.05
    waited=$((waited + 1))
    if [ "$waited" -gt 1200 ] || ! kill -0 "$pull" 2>/dev/null; then
      echo "$label: the first pull ended or stalled before it held 200 sectors"; exit 1
    fi
    if [ -f "$out" ]; then kept=$(( $(stat -c %s "$out") / 512 )); fi
  done
  kill -INT "$pull"
  if wait "$pull"; then echo "$label: the interrupted pull claims success"; exit 1; fi
  kept=$(( $(stat -c %s "$out") / 512 ))
  echo "$label: interrupted pull kept $kept of 1000 sectors"
  "$RVPLAYER" offload pull --iface vcan0 --node "$node" --out "$out" --quiet | tee "$W/pull_$label.txt"
  cmp "$MEDIUM" "$out"
  if [ "$kept" -lt 1000 ]; then
    grep -q "resumed after $kept sectors" "$W/pull_$label.txt" || { echo "$label: did not resume after $kept sectors"; exit 1; }
  fi
  # From scratch, timed.
  local t0 t1
  t0=$(date +%s.%N)
  "$RVPLAYER" offload pull --iface vcan0 --node "$node" --out "$W/fresh_$label.img" --fresh --quiet
  t1=$(date +%s.%N)
  cmp "$MEDIUM" "$W/fresh_$label.img"
  echo "$label: fresh pull of 0.5 MiB in $(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }') s (TCG guest, vcan)"
  kill -INT "$server"
  wait "$server"
  cat "$W/server_$label.txt"
  echo "$label: OK"
}

pull_and_compare x86-64 3 "$SERVER_X86"
if [ -n "$SERVER_A7" ]; then
  pull_and_compare cortex-a7 4 qemu-arm -L /usr/arm-linux-gnueabihf "$SERVER_A7"
fi
echo "offload over SocketCAN: all OK"
