# tests for host_tools/forensics (host only).
rvp_add_gtest(host_tools_forensics_test
  SOURCES nsga2_test.cpp root_cause_search_test.cpp start_time_test.cpp
          gradual_validation_test.cpp
  LIBS rvp_forensics HOST_ONLY)
rvp_add_gtest(host_tools_diagnosis_report_test SOURCES diagnosis_report_test.cpp
  LIBS rvp_diagnosis_report rvp_proto_host HOST_ONLY)
rvp_add_gtest(host_tools_mayday_baseline_test SOURCES mayday_baseline_test.cpp LIBS rvp_diagnosis HOST_ONLY)
# Attack-suite cases end to end (field simulator + on-board logger + sysid + diagnosis).
rvp_add_gtest(host_tools_attack_diagnosis_e2e_test
  SOURCES attack_diagnosis_e2e_test.cpp ${CMAKE_SOURCE_DIR}/tests/host_tools/sysid/profile_flights.cpp
  LIBS rvp_diagnosis rvp_replay_eval rvp_sysid HOST_ONLY)
target_compile_definitions(host_tools_attack_diagnosis_e2e_test PRIVATE RVP_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/scenarios")
target_include_directories(host_tools_attack_diagnosis_e2e_test PRIVATE ${CMAKE_SOURCE_DIR}/tests/host_tools/sysid)
# The spoofing cases of the attack suite, one per spoofed sensor kind (issue 7, Table V).
rvp_add_gtest(host_tools_spoofing_suite_e2e_test
  SOURCES spoofing_suite_e2e_test.cpp ${CMAKE_SOURCE_DIR}/tests/host_tools/sysid/profile_flights.cpp
  LIBS rvp_diagnosis rvp_replay_eval rvp_sysid HOST_ONLY)
target_compile_definitions(host_tools_spoofing_suite_e2e_test PRIVATE RVP_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/scenarios")
target_include_directories(host_tools_spoofing_suite_e2e_test PRIVATE ${CMAKE_SOURCE_DIR}/tests/host_tools/sysid)
