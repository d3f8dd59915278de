# Cross-target proofs. Every program added here is built three times (host, cortex-a7 sub-build,
# cortex-m4 sub-build, see cmake/rvp_cross.cmake); on the host a ctest runs all three and compares
# their output bit for bit (compare_outputs.sh).

# rvp_add_cross_program(<name> SOURCES ... [LIBS ...] [DEFINITIONS ...] [OPTIONS ...])
# Builds <name> for the current target: an executable on host/A7, a semihosting ELF on M4.
function(rvp_add_cross_program name)
  cmake_parse_arguments(P "" "" "SOURCES;LIBS;DEFINITIONS;OPTIONS" ${ARGN})
  if(RVP_TARGET STREQUAL "cortex-m4")
    rvp_add_m4_program(${name} SOURCES ${P_SOURCES} LIBS ${P_LIBS})
  else()
    add_executable(${name} ${P_SOURCES})
    target_link_libraries(${name} PRIVATE ${P_LIBS} rvp_core rvp_platform_linux)
  endif()
  target_link_libraries(${name} PRIVATE rvp_warnings)
  if(P_DEFINITIONS)
    target_compile_definitions(${name} PRIVATE ${P_DEFINITIONS})
  endif()
  if(P_OPTIONS)
    target_compile_options(${name} PRIVATE ${P_OPTIONS})
  endif()
  # Each target also runs its own copy standalone (A7/M4 through CMAKE_CROSSCOMPILING_EMULATOR).
  add_test(NAME ${name}_runs COMMAND ${name})
endfunction()

# rvp_add_cross_compare(NAME <test> PROGRAM <program> [EXPECT_DIFFER] [ARGS ...])
# Host only: a ctest that runs <program> on all three targets and compares stdout.
function(rvp_add_cross_compare)
  cmake_parse_arguments(C "EXPECT_DIFFER" "NAME;PROGRAM" "ARGS" ${ARGN})
  if(NOT RVP_IS_HOST OR NOT RVP_CROSS_TARGETS)
    return()
  endif()
  file(RELATIVE_PATH _rel ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR})
  set(_flag "")
  if(C_EXPECT_DIFFER)
    set(_flag --expect-differ)
  endif()
  add_test(NAME ${C_NAME}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/compare_outputs.sh ${_flag}
      $<TARGET_FILE:${C_PROGRAM}>
      ${RVP_A7_BINARY_DIR}/${_rel}/${C_PROGRAM}
      ${RVP_M4_BINARY_DIR}/${_rel}/${C_PROGRAM}.elf
      ${C_ARGS})
  set_tests_properties(${C_NAME} PROPERTIES LABELS cross)
endfunction()

# The M4 start-up itself: .data/.bss/constructors/FPU/exit code, checked on the M4 only.
if(RVP_TARGET STREQUAL "cortex-m4")
  rvp_add_m4_program(m4_startup_check SOURCES m4_startup_check.cpp)
  add_test(NAME m4_startup_check COMMAND m4_startup_check)
  # Exit codes reach the host: a program returning 3 must make the test runner see 3.
  rvp_add_m4_program(m4_exit_code_check SOURCES m4_exit_code_check.cpp)
  add_test(NAME m4_exit_code_check COMMAND m4_exit_code_check)
  set_tests_properties(m4_exit_code_check PROPERTIES WILL_FAIL ON)
  # The STM32F427 link (flash at 0x08000000) booted on QEMU's STM32F405 machine: proves the
  # Pixhawk-class linker script and vector placement, not only the QEMU-board one.
  rvp_add_m4_program(m4_startup_check_stm32f427 SOURCES m4_startup_check.cpp BOARD stm32f427)
  add_test(NAME m4_startup_check_stm32f427 COMMAND m4_startup_check_stm32f427)
  set_tests_properties(m4_startup_check_stm32f427 PROPERTIES ENVIRONMENT RVP_M4_MACHINE=netduinoplus2)
endif()

# Host: run each sub-build's own test suite (A7 GoogleTests under qemu-arm, M4 images under
# qemu-system-arm) as part of `ctest --preset host`.
if(RVP_IS_HOST AND RVP_CROSS_TARGETS)
  add_test(NAME cortex_a7_suite COMMAND ${CMAKE_CTEST_COMMAND} --test-dir ${RVP_A7_BINARY_DIR} --output-on-failure -j 2)
  add_test(NAME cortex_m4_suite COMMAND ${CMAKE_CTEST_COMMAND} --test-dir ${RVP_M4_BINARY_DIR} --output-on-failure -j 2)
  set_tests_properties(cortex_a7_suite cortex_m4_suite PROPERTIES LABELS cross)
endif()

# No libm transcendental and no heap referenced from core/ objects, on every target.
add_test(NAME core_symbols_${RVP_TARGET}
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_core_symbols.sh ${CMAKE_NM} $<TARGET_FILE:rvp_core>)
# ...and the check itself can fail: an archive that calls sinf must be rejected.
add_library(rvp_symbol_check_canary STATIC EXCLUDE_FROM_ALL symbol_check_canary.cpp)
add_test(NAME core_symbols_canary_build
  COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target rvp_symbol_check_canary)
add_test(NAME core_symbols_canary_rejected
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_core_symbols.sh ${CMAKE_NM} $<TARGET_FILE:rvp_symbol_check_canary>)
set_tests_properties(core_symbols_canary_rejected PROPERTIES WILL_FAIL ON DEPENDS core_symbols_canary_build)

# Determinism proof: golden vectors through core/math, Eigen and the model step.
rvp_add_cross_program(golden_vectors SOURCES golden_vectors.cpp LIBS rvp_eigen)
rvp_add_cross_compare(NAME determinism_golden_vectors PROGRAM golden_vectors)
# Negative control: the same program with the C library's transcendentals must diverge
# (newlib on the M4 vs glibc on x86-64/A7), showing the comparison can fail.
rvp_add_cross_program(golden_vectors_libm SOURCES golden_vectors.cpp LIBS rvp_eigen DEFINITIONS RVP_GOLDEN_USE_LIBM)
rvp_add_cross_compare(NAME determinism_negative_libm PROGRAM golden_vectors_libm EXPECT_DIFFER)
# Second negative control: contraction to FMA allowed in the golden TU.
rvp_add_cross_program(golden_vectors_contract SOURCES golden_vectors.cpp LIBS rvp_eigen OPTIONS -ffp-contract=fast)
rvp_add_cross_compare(NAME determinism_negative_contract PROGRAM golden_vectors_contract EXPECT_DIFFER)

# The log encoder writes the same bytes on every target: a fixed stream of framed log records
# (tests/core/proto/record_stream.hpp), digests compared; proto_record_stream_test decodes it.
rvp_add_cross_program(encoder_stream SOURCES encoder_stream.cpp)
rvp_add_cross_compare(NAME encoder_stream_cross PROGRAM encoder_stream)

# HIL bit-identity (issue 5): the on-board log of one recorded flight written by rvplayer fly
# (x86-64), by the M4 image under qemu-system-arm, by the A7 firmware build under qemu-arm and by
# the same Linux firmware natively must be byte-identical (hil/hil_identity.sh).
if(RVP_IS_HOST AND RVP_CROSS_TARGETS)
  add_test(NAME hil_log_identity_cross
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hil/hil_identity.sh
      $<TARGET_FILE:rvplayer> $<TARGET_FILE:hil_firmware_linux>
      ${RVP_A7_BINARY_DIR}/platform/linux/hil_firmware_linux
      ${RVP_M4_BINARY_DIR}/platform/stm32/firmware/hil_firmware_m4.elf
      ${CMAKE_CURRENT_SOURCE_DIR}/hil/hil_identity_flight.txtpb
      ${CMAKE_SOURCE_DIR}/scenarios/profile/profile_quad_steps.txtpb)
  set_tests_properties(hil_log_identity_cross PROPERTIES LABELS cross TIMEOUT 300)
endif()
