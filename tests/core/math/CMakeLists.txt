# tests for core/math. Each sweep checks >= 10^6 inputs per function on the host.
# Under qemu-arm the Cortex-A7 build runs the same sweeps with fewer points (RVP_MATH_SWEEP_HALF)
# to keep the A7 run short; the host keeps the full 10^6.
set(_rvp_math_tests basic trig inverse_trig exp_log hyperbolic)
foreach(_t ${_rvp_math_tests})
  rvp_add_gtest(core_math_${_t}_test SOURCES ${_t}_test.cpp LIBS rvp_core)
  if(TARGET core_math_${_t}_test AND RVP_TARGET STREQUAL "cortex-a7" AND DEFINED RVP_MATH_A7_SWEEP_HALF)
    target_compile_definitions(core_math_${_t}_test PRIVATE RVP_MATH_SWEEP_HALF=${RVP_MATH_A7_SWEEP_HALF})
  endif()
endforeach()
