# tests for host_tools/forensics (host only).
rvp_add_gtest(host_tools_forensics_test
  SOURCES nsga2_test.cpp root_cause_search_test.cpp start_time_test.cpp percentile_test.cpp
          gradual_validation_test.cpp
  LIBS rvp_forensics HOST_ONLY)
rvp_add_gtest(host_tools_diagnosis_report_test SOURCES diagnosis_report_test.cpp
  LIBS rvp_diagnosis_report rvp_proto_host HOST_ONLY)
rvp_add_gtest(host_tools_mayday_baseline_test SOURCES mayday_baseline_test.cpp LIBS rvp_diagnosis HOST_ONLY)
rvp_add_gtest(host_tools_state_replay_test SOURCES state_replay_test.cpp LIBS rvp_diagnosis HOST_ONLY)
rvp_add_gtest(host_tools_side_slip_test SOURCES side_slip_test.cpp LIBS rvp_diagnosis HOST_ONLY)
# Attack-suite cases end to end (field simulator + on-board logger + sysid + diagnosis).
# Shared by the attack-suite e2e tests: fly a suite case with the logger, ground-truth checks.
add_library(rvp_attack_case_support STATIC attack_case_support.cpp
  ${CMAKE_SOURCE_DIR}/tests/host_tools/sysid/profile_flights.cpp)
target_link_libraries(rvp_attack_case_support PUBLIC rvp_diagnosis rvp_replay_eval rvp_sysid GTest::gtest)
target_compile_definitions(rvp_attack_case_support PRIVATE RVP_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/scenarios")
target_include_directories(rvp_attack_case_support PRIVATE ${CMAKE_SOURCE_DIR}/tests/host_tools/sysid)
rvp_add_gtest(host_tools_attack_diagnosis_e2e_test
  SOURCES attack_diagnosis_e2e_test.cpp
  LIBS rvp_attack_case_support HOST_ONLY)
target_compile_definitions(host_tools_attack_diagnosis_e2e_test PRIVATE RVP_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/scenarios")
# The non-spoofing kinds of the suite (strong disturbance, defective checks, tampering).
rvp_add_gtest(host_tools_nonspoofing_suite_e2e_test
  SOURCES nonspoofing_suite_e2e_test.cpp
  LIBS rvp_attack_case_support HOST_ONLY)
# The spoofing cases of the attack suite, one per spoofed sensor kind (issue 7, Table V).
rvp_add_gtest(host_tools_spoofing_suite_e2e_test
  SOURCES spoofing_suite_e2e_test.cpp
  LIBS rvp_attack_case_support HOST_ONLY)
# The CLI path of `rvplayer eval attacks` on a two-case rover suite (a few seconds).
add_test(NAME host_tools_eval_attacks_cli
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_eval_attacks_test.sh $<TARGET_FILE:rvplayer>
          ${CMAKE_SOURCE_DIR}/scenarios ${CMAKE_CURRENT_BINARY_DIR}/cli_eval_attacks_work)
