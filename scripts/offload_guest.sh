#!/bin/bash
# Runs inside the SocketCAN guest of scripts/vm_can.sh (used by scripts/demo.sh): a vehicle serves
# MEDIUM on vcan0 (offload_server_linux, run through `qemu-arm` when it is the Cortex-A7 build)
# and `rvplayer offload pull` copies it to PULLED over the kernel's CAN stack.
# Usage: offload_guest.sh RVPLAYER SERVER MEDIUM PULLED [qemu-arm]
set -euo pipefail
RVPLAYER=$1 SERVER=$2 MEDIUM=$3 PULLED=$4
RUN=()
if [ "${5:-}" = qemu-arm ]; then RUN=(qemu-arm -L /usr/arm-linux-gnueabihf); fi
"${RUN[@]}" "$SERVER" "$MEDIUM" vcan0 0 30 > /tmp/offload_server.txt 2>&1 &
SERVER_PID=$!
sleep 0.5
STATUS=0
"$RVPLAYER" offload pull --iface vcan0 --out "$PULLED" --fresh --quiet || STATUS=$?
kill -INT "$SERVER_PID" 2>/dev/null || true
wait "$SERVER_PID" || true
echo "vehicle: $(cat /tmp/offload_server.txt)"
exit "$STATUS"
