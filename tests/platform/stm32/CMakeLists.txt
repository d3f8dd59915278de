# tests for platform/stm32 code that can run on the host: the bxCAN driver over a register model
# (QEMU has no bxCAN). The driver is compiled here with the embedded flags, as on the M4.
if(RVP_IS_HOST)
  add_library(rvp_bxcan_host STATIC ${CMAKE_SOURCE_DIR}/platform/stm32/bxcan_port.cpp)
  target_link_libraries(rvp_bxcan_host PUBLIC rvp_hal PRIVATE rvp_warnings rvp_embedded_flags)
  rvp_add_gtest(platform_stm32_bxcan_port_test SOURCES bxcan_port_test.cpp bxcan_model.cpp
    LIBS rvp_bxcan_host rvp_warnings HOST_ONLY)
endif()
