# Cortex-A7 embedded Linux: arm-linux-gnueabihf GCC + glibc; binaries run under qemu-arm (user mode).
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(RVP_TARGET cortex-a7 CACHE STRING "rvplayer target" FORCE)

set(CMAKE_C_COMPILER arm-linux-gnueabihf-gcc)
set(CMAKE_CXX_COMPILER arm-linux-gnueabihf-g++)

# VFPv4 scalar only: NEON flushes denormals, so no NEON for model math (DESIGN.md §5).
set(RVP_ARCH_FLAGS "-mcpu=cortex-a7 -mfpu=vfpv4 -mfloat-abi=hard")
set(CMAKE_C_FLAGS_INIT "${RVP_ARCH_FLAGS}")
set(CMAKE_CXX_FLAGS_INIT "${RVP_ARCH_FLAGS}")

set(CMAKE_CROSSCOMPILING_EMULATOR "qemu-arm;-L;/usr/arm-linux-gnueabihf")

set(CMAKE_FIND_ROOT_PATH /usr/arm-linux-gnueabihf)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
