# platform/linux: POSIX HAL (host and Cortex-A7): assert handler, monotonic clock, file block
# device, SCHED_FIFO control thread, log writer thread (header-only template).
find_package(Threads REQUIRED)
add_library(rvp_platform_linux STATIC
  assert_handler.cpp
  monotonic_clock.cpp
  file_block_device.cpp
  control_thread.cpp)
target_link_libraries(rvp_platform_linux PUBLIC rvp_core rvp_storage Threads::Threads PRIVATE rvp_warnings)
# 64-bit file offsets on 32-bit ARM Linux too (media larger than 2 GiB).
target_compile_definitions(rvp_platform_linux PRIVATE _FILE_OFFSET_BITS=64)
