# tests for host_tools/sysid. Profile flights are flown in the test from scenarios/profile.
rvp_add_gtest(host_tools_sysid_test
  SOURCES profile_flights.cpp identification_test.cpp trace_errors_test.cpp model_file_test.cpp
  LIBS rvp_sysid rvp_fieldsim HOST_ONLY)
target_compile_definitions(host_tools_sysid_test PRIVATE
  RVP_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/scenarios")
