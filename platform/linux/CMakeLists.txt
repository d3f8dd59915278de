# platform/linux: POSIX HAL (host and Cortex-A7): assert handler, monotonic clock, file block
# device, file byte source, SocketCAN port, SCHED_FIFO control thread, log writer thread
# (header-only template), and the Linux firmware image hil_firmware_linux.
find_package(Threads REQUIRED)
add_library(rvp_platform_linux STATIC
  assert_handler.cpp
  monotonic_clock.cpp
  file_block_device.cpp
  file_byte_source.cpp
  socketcan_port.cpp
  offload_task.cpp
  control_thread.cpp)
target_link_libraries(rvp_platform_linux PUBLIC rvp_core rvp_storage Threads::Threads PRIVATE rvp_warnings)
# 64-bit file offsets on 32-bit ARM Linux too (media larger than 2 GiB).
target_compile_definitions(rvp_platform_linux PRIVATE _FILE_OFFSET_BITS=64)

# The Linux firmware build (x86-64 and Cortex-A7): HIL playback of a `rvplayer fly` run
# (sensors.bin + hil_inputs.bin -> onboard.rvlog), see firmware_main.cpp.
add_executable(hil_firmware_linux firmware_main.cpp)
target_link_libraries(hil_firmware_linux PRIVATE rvp_platform_linux rvp_storage rvp_core rvp_warnings)
target_compile_definitions(hil_firmware_linux PRIVATE _FILE_OFFSET_BITS=64)

# The Linux vehicle's log offload over SocketCAN (x86-64 and Cortex-A7): serves a log medium to
# `rvplayer offload pull` (storage/OFFLOAD.md). Usage: offload_server_linux MEDIUM IFACE [NODE] [IDLE_S].
add_executable(offload_server_linux offload_server_main.cpp)
target_link_libraries(offload_server_linux PRIVATE rvp_platform_linux rvp_storage rvp_core rvp_warnings)
target_compile_definitions(offload_server_linux PRIVATE _FILE_OFFSET_BITS=64)
