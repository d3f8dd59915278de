#!/bin/sh
# Installs every Debian package the build and the tests need. Idempotent: when all packages are
# already installed it touches nothing (no apt-get update), so it is cheap to call every time.
# Run as root (or with sudo available). Usage: scripts/bootstrap.sh
# qemu-system-x86, busybox-static, cpio and iproute2 are for scripts/vm_can.sh (the SocketCAN tests'
# guest; it fetches its kernel .deb itself); can-utils (candump, cansend) only helps debugging there.
set -eu

PACKAGES="
  build-essential cmake ninja-build pkg-config
  libeigen3-dev
  protobuf-compiler libprotobuf-dev
  googletest libgtest-dev libgmock-dev
  gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib
  g++-arm-linux-gnueabihf
  qemu-user qemu-system-arm
  binutils
  libssl-dev
  qemu-system-x86 busybox-static cpio iproute2
  can-utils
"

missing=""
for p in $PACKAGES; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing="$missing $p"
  fi
done

if [ -z "$missing" ]; then
  echo "bootstrap: all packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "bootstrap: installing:$missing"
$SUDO apt-get update -q
# shellcheck disable=SC2086
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends $missing
