# platform/stm32: Cortex-M4F bare-metal start-up, linker scripts, semihosting, firmware images.
# bxcan_port + boards/stm32f427/can1_board: CAN1 driver and its board hook; compiled on every M4
# build, linked only where referenced (--gc-sections), unit-tested on the host over a register
# model (tests/platform/stm32).
add_library(rvp_platform_stm32 STATIC startup.cpp semihosting.cpp assert_handler.cpp
  semihost_file.cpp semihost_block_device.cpp bxcan_port.cpp boards/stm32f427/can1_board.cpp)
target_include_directories(rvp_platform_stm32 PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(rvp_platform_stm32 PUBLIC rvp_core rvp_storage PRIVATE rvp_warnings)

set(RVP_M4_LD_DIR ${CMAKE_CURRENT_SOURCE_DIR}/ld CACHE INTERNAL "")
set(RVP_M4_BOARDS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/boards CACHE INTERNAL "")

# rvp_add_m4_program(<name> SOURCES ... [LIBS ...] [BOARD mps2_an386|stm32f427])
# A semihosting ELF for the Cortex-M4F (default board: QEMU's mps2-an386), with a link map next
# to it (<name>.map) for the libm / heap checks. Run with platform/stm32/qemu/run-m4.sh.
function(rvp_add_m4_program name)
  cmake_parse_arguments(P "" "BOARD" "SOURCES;LIBS" ${ARGN})
  if(NOT P_BOARD)
    set(P_BOARD mps2_an386)
  endif()
  add_executable(${name} ${P_SOURCES})
  set_target_properties(${name} PROPERTIES SUFFIX ".elf")
  # The startup object must be linked whole: nothing references the vector table by name.
  target_link_libraries(${name} PRIVATE ${P_LIBS} -Wl,--whole-archive rvp_platform_stm32 -Wl,--no-whole-archive rvp_core)
  target_link_options(${name} PRIVATE
    -L${RVP_M4_LD_DIR} -T${RVP_M4_BOARDS_DIR}/${P_BOARD}/memory.ld
    -Wl,-Map=$<TARGET_FILE_DIR:${name}>/${name}.map)
  set_property(TARGET ${name} APPEND PROPERTY LINK_DEPENDS
    ${RVP_M4_BOARDS_DIR}/${P_BOARD}/memory.ld ${RVP_M4_LD_DIR}/sections.ld)
endfunction()

add_subdirectory(firmware)
