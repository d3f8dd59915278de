# tests/: mirrors the source tree. Unit tests are GoogleTest on the host and on the Cortex-A7
# (under qemu-arm, GoogleTest built from Debian's /usr/src/googletest); the Cortex-M4F runs
# semihosting programs under qemu-system-arm instead (no GoogleTest on bare metal).

if(RVP_IS_HOST)
  find_package(GTest REQUIRED)
  set(RVP_GTEST_LIBS GTest::gtest_main GTest::gmock)
elseif(RVP_TARGET STREQUAL "cortex-a7")
  set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
  set(BUILD_GMOCK ON CACHE BOOL "" FORCE)
  add_subdirectory(/usr/src/googletest ${CMAKE_BINARY_DIR}/googletest EXCLUDE_FROM_ALL)
  set(RVP_GTEST_LIBS gtest_main gmock)
endif()

# rvp_add_gtest(NAME SOURCES a.cpp b.cpp LIBS lib... [HOST_ONLY] [LABELS l...])
# Registers a GoogleTest executable on the host and (unless HOST_ONLY) on the Cortex-A7.
function(rvp_add_gtest name)
  cmake_parse_arguments(T "HOST_ONLY" "" "SOURCES;LIBS;LABELS" ${ARGN})
  if(RVP_TARGET STREQUAL "cortex-m4")
    return()
  endif()
  if(T_HOST_ONLY AND NOT RVP_IS_HOST)
    return()
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} rvp_platform_linux ${RVP_GTEST_LIBS})
  add_test(NAME ${name} COMMAND ${name})
  if(T_LABELS)
    set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}")
  endif()
endfunction()

add_subdirectory(core)
add_subdirectory(storage)
add_subdirectory(platform)
add_subdirectory(cross)
if(RVP_IS_HOST)
  add_subdirectory(host_tools)
endif()
