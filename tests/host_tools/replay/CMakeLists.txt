# tests for host_tools/replay (host only).
rvp_add_gtest(host_tools_replay_test
  SOURCES replay_policy_test.cpp replayer_test.cpp replay_executor_test.cpp accident_json_test.cpp
          sensor_synthesiser_test.cpp
          recorded_sensors_test.cpp whatif_semantics_test.cpp log_replay_input_test.cpp
  LIBS rvp_replay HOST_ONLY)
# End to end (field simulator + on-board logger + sysid + replay): a few seconds.
rvp_add_gtest(host_tools_replay_e2e_test
  SOURCES motivating_example_replay_test.cpp ${CMAKE_SOURCE_DIR}/tests/host_tools/sysid/profile_flights.cpp
  LIBS rvp_replay_eval rvp_sysid rvp_diagnosis HOST_ONLY)
target_compile_definitions(host_tools_replay_e2e_test PRIVATE RVP_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/scenarios")
target_include_directories(host_tools_replay_e2e_test PRIVATE ${CMAKE_SOURCE_DIR}/tests/host_tools/sysid)
# The CLI's argument checks on a real rover log (a few seconds: rover flights are 50 Hz).
add_test(NAME host_tools_replay_cli
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_replay_test.sh $<TARGET_FILE:rvplayer>
          ${CMAKE_SOURCE_DIR}/scenarios ${CMAKE_CURRENT_BINARY_DIR}/cli_replay_work)
