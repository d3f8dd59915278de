# tests for host_tools/forensics (host only).
rvp_add_gtest(host_tools_forensics_test
  SOURCES nsga2_test.cpp root_cause_search_test.cpp start_time_test.cpp
          gradual_validation_test.cpp
  LIBS rvp_forensics HOST_ONLY)
rvp_add_gtest(host_tools_diagnosis_report_test SOURCES diagnosis_report_test.cpp
  LIBS rvp_diagnosis_report rvp_proto_host HOST_ONLY)
