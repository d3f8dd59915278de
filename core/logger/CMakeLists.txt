# core/logger: sources are added to rvp_core with target_sources(rvp_core PRIVATE ...).
# The ring buffer pieces are header-only (templates); the list keeps them visible to IDEs and to
# the header self-containment check of the build.
target_sources(rvp_core PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/spsc_ring.hpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ring_record.hpp
  ${CMAKE_CURRENT_SOURCE_DIR}/priority_ring.hpp
  ${CMAKE_CURRENT_SOURCE_DIR}/logger_model.hpp
  ${CMAKE_CURRENT_SOURCE_DIR}/rate_policy.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/step_deviation.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/imu_interval_mean.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/observed_rates.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/disturbance_observer.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/record_builder.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gap_record_encoder.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/adaptive_logger.cpp)
