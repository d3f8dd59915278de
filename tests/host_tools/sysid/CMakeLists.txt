# tests for host_tools/sysid. Profile flights are flown in the test from scenarios/profile.
rvp_add_gtest(host_tools_sysid_test
  SOURCES profile_flights.cpp identification_test.cpp trace_errors_test.cpp model_file_test.cpp
  LIBS rvp_sysid rvp_fieldsim HOST_ONLY)
target_compile_definitions(host_tools_sysid_test PRIVATE
  RVP_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/scenarios")

# The CLI path (rvplayer fly --profile-trace -> sysid -> profile; corrupt and too-short profiles).
add_test(NAME host_tools_sysid_cli
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_sysid_test.sh $<TARGET_FILE:rvplayer>
          ${CMAKE_SOURCE_DIR}/scenarios ${CMAKE_CURRENT_BINARY_DIR}/cli_sysid_work)
