# tests for core/logger
find_package(Threads REQUIRED)
rvp_add_gtest(core_logger_spsc_ring_test SOURCES spsc_ring_test.cpp LIBS rvp_core rvp_warnings)
rvp_add_gtest(core_logger_priority_ring_test SOURCES priority_ring_test.cpp LIBS rvp_core rvp_warnings)
# Thread-heavy: host only (qemu-arm user mode serialises threads and is ~20x slower). Also run
# under the host-tsan preset.
rvp_add_gtest(core_logger_priority_ring_stress_test SOURCES priority_ring_stress_test.cpp
  LIBS rvp_core rvp_warnings Threads::Threads HOST_ONLY LABELS stress tsan)
# The adaptive logger (portable: host and Cortex-A7).
rvp_add_gtest(core_logger_rate_policy_test SOURCES rate_policy_test.cpp LIBS rvp_core rvp_warnings)
rvp_add_gtest(core_logger_disturbance_observer_test SOURCES disturbance_observer_test.cpp LIBS rvp_core rvp_warnings)
rvp_add_gtest(core_logger_imu_interval_mean_test SOURCES imu_interval_mean_test.cpp LIBS rvp_core rvp_warnings)
rvp_add_gtest(core_logger_observed_rates_test SOURCES observed_rates_test.cpp LIBS rvp_core rvp_warnings)
rvp_add_gtest(core_logger_adaptive_logger_test SOURCES adaptive_logger_test.cpp LIBS rvp_core rvp_warnings)
