# The host build drives two sub-builds of this same source tree, one per ARM target, so that one
# `ctest --preset host` runs the cross-target proofs (determinism digests, encoder streams, A7 unit
# tests under qemu-arm). Each sub-build is an ordinary CMake build with the target's toolchain file;
# the cortex-m4 / cortex-a7 presets build the same thing standalone.
include(ExternalProject)

foreach(_tool arm-none-eabi-g++ arm-linux-gnueabihf-g++ qemu-arm qemu-system-arm)
  find_program(_rvp_found_${_tool} ${_tool})
  if(NOT _rvp_found_${_tool})
    message(FATAL_ERROR "${_tool} not found. Run scripts/bootstrap.sh, or configure with -DRVP_CROSS_TARGETS=OFF to skip the cross-target tests.")
  endif()
endforeach()

set(RVP_M4_BINARY_DIR ${CMAKE_BINARY_DIR}/cross-m4)
set(RVP_A7_BINARY_DIR ${CMAKE_BINARY_DIR}/cross-a7)

foreach(_t m4 a7)
  if(_t STREQUAL "m4")
    set(_tc ${CMAKE_SOURCE_DIR}/toolchains/arm-none-eabi-cortex-m4.cmake)
    set(_bt Release)
  else()
    set(_tc ${CMAKE_SOURCE_DIR}/toolchains/arm-linux-gnueabihf-cortex-a7.cmake)
    set(_bt Release)
  endif()
  string(TOUPPER ${_t} _T)
  ExternalProject_Add(rvp_cross_${_t}
    SOURCE_DIR ${CMAKE_SOURCE_DIR}
    BINARY_DIR ${RVP_${_T}_BINARY_DIR}
    CMAKE_GENERATOR ${CMAKE_GENERATOR}
    CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${_tc} -DCMAKE_BUILD_TYPE=${_bt} -DRVP_BUILD_TESTS=ON
    BUILD_ALWAYS ON
    INSTALL_COMMAND ""
    USES_TERMINAL_BUILD ON)
endforeach()
