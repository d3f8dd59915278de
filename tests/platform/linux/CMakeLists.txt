# tests for platform/linux
find_package(Threads REQUIRED)
rvp_add_gtest(platform_linux_file_block_device_test SOURCES file_block_device_test.cpp
  LIBS rvp_platform_linux rvp_storage rvp_warnings)
rvp_add_gtest(platform_linux_writer_thread_test SOURCES writer_thread_test.cpp
  LIBS rvp_platform_linux rvp_storage rvp_warnings Threads::Threads HOST_ONLY LABELS stress tsan)
# SocketCAN: the plain binary skips where the interface is missing (this host's kernel has no CAN);
# socketcan_port_vm runs it in a qemu guest with vcan0 (scripts/vm_can.sh, ~15 s under TCG; exit
# 77 = the machine cannot run the VM -> SKIP). One VM boot per suite: not repeated under sanitizers.
rvp_add_gtest(platform_linux_socketcan_port_test SOURCES socketcan_port_test.cpp
  LIBS rvp_platform_linux rvp_warnings)
if(RVP_IS_HOST AND NOT RVP_SANITIZE)
  add_test(NAME socketcan_port_vm
    COMMAND ${PROJECT_SOURCE_DIR}/scripts/vm_can.sh $<TARGET_FILE:platform_linux_socketcan_port_test>)
  set_tests_properties(socketcan_port_vm PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180 LABELS vm
    ENVIRONMENT RVP_CAN_REAL_KERNEL=1)
endif()
# CAN log offload end to end over real SocketCAN (storage/OFFLOAD.md): in the same kind of guest,
# offload_server_linux serves a 0.5 MiB medium on vcan0 and `rvplayer offload pull` copies it,
# interrupted and resumed, then fresh; byte-identical (offload_vm_guest.sh). The Cortex-A7 build
# of the server (under qemu-arm in the guest) serves it too when the cross trees are built.
if(RVP_IS_HOST AND NOT RVP_SANITIZE)
  set(_a7_offload_server "")
  if(RVP_CROSS_TARGETS)
    set(_a7_offload_server ${RVP_A7_BINARY_DIR}/platform/linux/offload_server_linux)
  endif()
  add_test(NAME offload_socketcan_vm
    COMMAND ${PROJECT_SOURCE_DIR}/scripts/vm_can.sh ${CMAKE_CURRENT_SOURCE_DIR}/offload_vm_guest.sh
      $<TARGET_FILE:rvplayer> $<TARGET_FILE:offload_server_linux> ${_a7_offload_server})
  # The guest sees the host's root read-only but a fresh /tmp, and the working directory shared:
  # run from the source tree so the scripts and the build tree inside it are visible wherever the
  # clone lives (a CI clone under /tmp included).
  set_tests_properties(offload_socketcan_vm PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS vm
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()
