# tests for host_tools/fieldsim. Scenario files are read from the source tree.
rvp_add_gtest(host_tools_fieldsim_plant_test SOURCES quad_plant_test.cpp rover_plant_test.cpp wind_field_test.cpp
  LIBS rvp_fieldsim HOST_ONLY)
rvp_add_gtest(host_tools_fieldsim_calibration_test SOURCES preflight_calibration_test.cpp
  LIBS rvp_fieldsim HOST_ONLY)
target_compile_definitions(host_tools_fieldsim_calibration_test PRIVATE
  RVP_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/scenarios")
rvp_add_gtest(host_tools_fieldsim_flight_test
  SOURCES scenario_loader_test.cpp mission_flight_test.cpp motivating_example_test.cpp
          attack_flight_test.cpp determinism_test.cpp
  LIBS rvp_fieldsim HOST_ONLY)
target_compile_definitions(host_tools_fieldsim_flight_test PRIVATE
  RVP_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/scenarios")
