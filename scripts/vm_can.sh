#!/bin/bash
# vm_can.sh — run one host command inside a throw-away x86-64 QEMU guest that has SocketCAN.
#
# Why: the build host's kernel has no CAN at all, yet the SocketCAN port (platform/linux) and the
# offload client must be tested on a real kernel CAN stack. The guest boots Debian's stock kernel
# (fetched once as a .deb, unpacked, never installed) with a tiny busybox initramfs that loads
# can, can_raw, vcan (+ dependencies), then chroots into the HOST's root file system shared
# read-only over virtio-9p, so host binaries run unchanged. The current directory is shared
# read-write at the same path; /tmp and /run are fresh tmpfs in the guest. vcan0 and vcan1 are up; vcan2 exists but is down.
#
# Usage:  scripts/vm_can.sh COMMAND [ARGS...]    e.g. scripts/vm_can.sh build/host/tests/.../socketcan_port_test
# Exit:   the command's own status; 77 = this machine cannot run the VM (a tool, the kernel
#         package or a guest feature is missing; the message says what) -> ctest SKIP_RETURN_CODE;
#         124 = timed out; 125 = the guest booted but reported no status; 2 = usage.
# Env:    RVP_VM_CACHE   cache dir (kernel .deb, vmlinuz, initramfs); default
#                        ${XDG_CACHE_HOME:-$HOME/.cache}/rvplayer-vm
#         RVP_VM_KVER    kernel version, e.g. 6.1.0-58-amd64 (default: what linux-image-amd64
#                        depends on, else the newest one already cached)
#         RVP_VM_MODULES extra kernel modules to load (dependencies are resolved)
#         RVP_VM_MEM (MiB, 768)  RVP_VM_SMP (2)  RVP_VM_TIMEOUT (s, 170)  RVP_VM_QEMU_ARGS (extra)
#         RVP_* and GTEST_* variables of the caller are passed to the command.
# Cost:   no KVM here, so TCG: ~10 s a run once cached; the first run downloads ~70 MB and builds
#         the initramfs (~1 min).
set -euo pipefail

readonly EXIT_ENV=77
readonly GUEST_MODULES="can can_raw vcan virtio_pci 9pnet_virtio 9p ${RVP_VM_MODULES:-}"
CACHE=${RVP_VM_CACHE:-${XDG_CACHE_HOME:-${HOME:-/root}/.cache}/rvplayer-vm}
CLEANUP=()  # temporary dirs, removed on any exit (an unpacked kernel is ~400 MB)

temp_dir() {  # temp_dir VAR PARENT: a new directory, removed at exit
  local d
  d=$(mktemp -d "$2/.vm_can.XXXXXX")
  CLEANUP+=("$d")
  printf -v "$1" '%s' "$d"
}

env_fail() {
  echo "vm_can: cannot run the CAN test VM on this machine: $*" >&2
  exit "$EXIT_ENV"
}

need_tool() {  # need_tool COMMAND DEBIAN_PACKAGE
  command -v "$1" >/dev/null 2>&1 ||
    env_fail "'$1' not found; install it with: apt-get install --no-install-recommends $2 (or run scripts/bootstrap.sh)"
}

check_tools() {
  need_tool qemu-system-x86_64 qemu-system-x86
  need_tool busybox busybox-static
  need_tool cpio cpio
  need_tool gzip gzip
  need_tool dpkg-deb dpkg
  need_tool apt-get apt
  need_tool timeout coreutils
  need_tool ip iproute2  # runs inside the guest, from the shared host root
  # The initramfs has no libraries: a dynamically linked busybox cannot run there.
  if ldd "$(command -v busybox)" >/dev/null 2>&1; then
    env_fail "busybox on PATH is dynamically linked; install the static one: apt-get install busybox-static"
  fi
}

# The kernel version to boot: explicit, else Debian's current default, else the newest cached one.
resolve_kver() {
  if [ -n "${RVP_VM_KVER:-}" ]; then
    echo "$RVP_VM_KVER"
    return
  fi
  local v
  v=$(apt-cache depends linux-image-amd64 2>/dev/null | sed -n 's/^ *Depends: linux-image-\([0-9][^ ]*\)$/\1/p' | head -n 1)
  if [ -z "$v" ]; then
    v=$(ls "$CACHE" 2>/dev/null | sed -n 's/^vmlinuz-//p' | sort -V | tail -n 1)
  fi
  [ -n "$v" ] || env_fail "cannot tell which Debian kernel to use (apt-cache knows no linux-image-amd64); run 'apt-get update' or set RVP_VM_KVER"
  echo "$v"
}

# Downloads linux-image-$kver's .deb into the cache once.
fetch_kernel_deb() {
  local kver=$1 deb="$CACHE/linux-image-$1.deb" tmp
  [ -s "$deb" ] && return 0
  echo "vm_can: downloading linux-image-$kver (once, ~70 MB) into $CACHE" >&2
  temp_dir tmp "$CACHE"
  if ! (cd "$tmp" && apt-get download "linux-image-$kver" >/dev/null 2>"$tmp/err"); then
    sed 's/^/  apt-get: /' "$tmp/err" >&2
    env_fail "could not download linux-image-$kver (no package source? try 'apt-get update', or set RVP_VM_KVER to an available version)"
  fi
  mv "$tmp"/linux-image-*.deb "$deb"
}

# Prints, in load order (dependencies first), the module files needed for $GUEST_MODULES, found
# under $1 (an unpacked lib/modules/KVER). The .deb carries no modules.dep, so the closure comes
# from each module's own "depends=" field.
module_closure() {
  local root=$1 f n
  declare -gA MOD_PATH=() MOD_DONE=()
  while IFS= read -r f; do
    n=$(basename "$f"); n=${n%%.ko*}; MOD_PATH[${n//-/_}]=$f
  done < <(find "$root" -name '*.ko' -o -name '*.ko.xz' -o -name '*.ko.zst')
  for n in $GUEST_MODULES; do visit_module "$n"; done
}

module_bytes() {  # the uncompressed module on stdout
  case $1 in
    *.xz) xz -dc "$1" ;;
    *.zst) zstd -dcq "$1" ;;
    *) cat "$1" ;;
  esac
}

visit_module() {
  local n=${1//-/_} d
  [ -n "${MOD_DONE[$n]:-}" ] && return 0
  MOD_DONE[$n]=1
  [ -n "${MOD_PATH[$n]:-}" ] || env_fail "kernel module '$n' is not in linux-image-$KVER (built in, or another kernel? set RVP_VM_MODULES/RVP_VM_KVER)"
  for d in $(module_bytes "${MOD_PATH[$n]}" | tr '\0' '\n' | sed -n 's/^depends=//p' | tr ',' ' '); do
    visit_module "$d"
  done
  echo "${MOD_PATH[$n]}"
}

# The guest's /init: load the modules, mount the shares, chroot into the host root and run the
# per-run script the host wrote into the control share. Markers on the console tell the host why a
# run failed before the command started.
write_init() {
  cat > "$1" <<'INIT'
#!/bin/busybox sh
/bin/busybox --install -s /bin
mount -t proc proc /proc
mount -t sysfs sys /sys
mount -t devtmpfs dev /dev
for m in $(cat /modules/order); do
  insmod "/modules/$m" || echo "vm_can-guest: insmod $m failed"
done
stop() { echo "VM_CAN_ENV: $*"; poweroff -f; }
p9="-t 9p -o trans=virtio,version=9p2000.L,msize=262144"
mount $p9,ro hostroot /host || stop "virtio-9p mount of the host root failed"
mount -t proc proc /host/proc
mount -t sysfs sys /host/sys
mount -t devtmpfs dev /host/dev
mount -t tmpfs tmp /host/tmp
mount -t tmpfs run /host/run
mkdir -p /host/run/vm_can
mount $p9 ctl /host/run/vm_can || stop "virtio-9p mount of the control share failed"
wd=$(cat /host/run/vm_can/wd)
mkdir -p "/host$wd"
mount $p9 work "/host$wd" || stop "virtio-9p mount of the working directory failed"
echo "VM_CAN_BOOTED"
chroot /host /bin/bash /run/vm_can/guest.sh
poweroff -f
INIT
  chmod 755 "$1"
}

# Builds (once per kernel and module list) vmlinuz-KVER and the initramfs in the cache.
prepare_boot_files() {
  local key tree root f
  key=$(echo "$GUEST_MODULES" | tr -s ' ' | md5sum | cut -c1-10)
  INITRD="$CACHE/initrd-$KVER-$key.cpio.gz"
  VMLINUZ="$CACHE/vmlinuz-$KVER"
  [ -s "$INITRD" ] && [ -s "$VMLINUZ" ] && return 0
  fetch_kernel_deb "$KVER"
  echo "vm_can: building the guest initramfs for $KVER (once)" >&2
  temp_dir tree "$CACHE"
  temp_dir root "$CACHE"
  dpkg-deb -x "$CACHE/linux-image-$KVER.deb" "$tree" || { rm -f "$CACHE/linux-image-$KVER.deb"; env_fail "cannot unpack linux-image-$KVER.deb (removed from $CACHE: the next run downloads it again)"; }
  mkdir -p "$root"/{bin,dev,proc,sys,host,modules}
  cp "$(command -v busybox)" "$root/bin/busybox"
  module_closure "$tree/lib/modules/$KVER" > "$root/modules.list"
  : > "$root/modules/order"
  while IFS= read -r f; do
    local base; base=$(basename "$f"); base=${base%%.ko*}.ko
    module_bytes "$f" > "$root/modules/$base"
    echo "$base" >> "$root/modules/order"
  done < "$root/modules.list"
  rm "$root/modules.list"
  write_init "$root/init"
  (cd "$root" && find . | cpio -o -H newc --quiet | gzip -1) > "$tree/initrd"
  # Renames, so a concurrent run never sees a half-written file.
  mv "$tree/boot/vmlinuz-$KVER" "$VMLINUZ"
  mv "$tree/initrd" "$INITRD"
}

# The per-run script, run by the guest's bash inside the chroot.
write_guest_script() {
  local ctl=$1; shift
  {
    echo 'export PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin HOME=/tmp LC_ALL=C TERM=dumb'
    local v
    for v in $(compgen -e | grep -E '^(RVP_|GTEST_)' || true); do
      printf 'export %s=%q\n' "$v" "${!v}"
    done
    echo 'for i in vcan0 vcan1; do'
    echo '  { ip link add dev $i type vcan && ip link set $i up; } || { echo "VM_CAN_ENV: cannot create $i"; exit 0; }'
    echo 'done'
    echo 'ip link add dev vcan2 type vcan || { echo "VM_CAN_ENV: cannot create vcan2"; exit 0; }'
    printf 'cd %q || { echo "VM_CAN_ENV: no working directory in the guest"; exit 0; }\n' "$PWD"
    printf '%q ' "$@"; echo
    echo 'echo $? > /run/vm_can/rc'
  } > "$ctl/guest.sh"
  printf '%s' "$PWD" > "$ctl/wd"
}

run_guest() {
  local ctl=$1 accel=tcg status
  [ -w /dev/kvm ] && accel=kvm
  set +e
  # shellcheck disable=SC2086  # RVP_VM_QEMU_ARGS is a word list on purpose
  timeout -k 5 "${RVP_VM_TIMEOUT:-170}" qemu-system-x86_64 -accel "$accel" -cpu max \
    -m "${RVP_VM_MEM:-768}" -smp "${RVP_VM_SMP:-2}" \
    -nodefaults -no-reboot -display none -monitor none -serial stdio \
    -kernel "$VMLINUZ" -initrd "$INITRD" -append "console=ttyS0 quiet loglevel=3 panic=-1" \
    -fsdev local,id=hostroot,path=/,security_model=none,readonly=on,multidevs=remap \
    -device virtio-9p-pci,fsdev=hostroot,mount_tag=hostroot \
    -fsdev local,id=ctl,path="$ctl",security_model=none -device virtio-9p-pci,fsdev=ctl,mount_tag=ctl \
    -fsdev local,id=work,path="$PWD",security_model=none -device virtio-9p-pci,fsdev=work,mount_tag=work \
    ${RVP_VM_QEMU_ARGS:-} </dev/null 2>"$ctl/qemu.err" | tr -d '\r' | tee "$ctl/console.log"
  status=${PIPESTATUS[0]}
  set -e
  if [ -s "$ctl/rc" ]; then
    exit "$(cat "$ctl/rc")"
  fi
  [ "$status" -eq 124 ] && { echo "vm_can: the guest timed out after ${RVP_VM_TIMEOUT:-170} s" >&2; exit 124; }
  local why; why=$(sed -n 's/^VM_CAN_ENV: //p' "$ctl/console.log" | head -n 1)
  [ -n "$why" ] && env_fail "$why"
  if ! grep -q '^VM_CAN_BOOTED' "$ctl/console.log"; then
    sed 's/^/  qemu: /' "$ctl/qemu.err" >&2
    env_fail "the guest did not boot (qemu status $status; see above)"
  fi
  echo "vm_can: the guest reported no exit status (qemu status $status)" >&2
  exit 125
}

main() {
  if [ $# -eq 0 ] || [ "$1" = "-h" ] || [ "$1" = "--help" ]; then
    sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//' >&2
    exit 2
  fi
  trap 'rm -rf "${CLEANUP[@]}"' EXIT
  check_tools
  mkdir -p "$CACHE" || env_fail "cannot create the cache directory $CACHE (set RVP_VM_CACHE)"
  KVER=$(resolve_kver)
  prepare_boot_files
  local ctl
  temp_dir ctl "${TMPDIR:-/tmp}"
  write_guest_script "$ctl" "$@"
  run_guest "$ctl"
}

main "$@"
