# core/math: deterministic float32 math (DESIGN.md §5). Sources are added to rvp_core.
target_sources(rvp_core PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/basic.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/trig.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/inverse_trig.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/exp_log.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/hyperbolic.cpp)
