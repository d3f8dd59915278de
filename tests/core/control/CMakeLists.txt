# tests for core/control
rvp_add_gtest(control_param_table_test SOURCES param_table_test.cpp LIBS rvp_core)
rvp_add_gtest(control_pid_test SOURCES pid_test.cpp LIBS rvp_core)
rvp_add_gtest(control_wp_nav_test SOURCES wp_nav_test.cpp LIBS rvp_core)
rvp_add_gtest(control_quad_mixer_test SOURCES quad_mixer_test.cpp LIBS rvp_core)
rvp_add_gtest(control_estimator_test SOURCES estimator_test.cpp LIBS rvp_core)
rvp_add_gtest(control_safety_checks_test SOURCES safety_checks_test.cpp LIBS rvp_core)
rvp_add_gtest(control_copter_autopilot_test SOURCES copter_autopilot_test.cpp LIBS rvp_core)
rvp_add_gtest(control_rover_autopilot_test SOURCES rover_autopilot_test.cpp LIBS rvp_core)
