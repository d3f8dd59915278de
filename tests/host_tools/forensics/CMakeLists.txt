# tests for host_tools/forensics (host only).
rvp_add_gtest(host_tools_forensics_test
  SOURCES nsga2_test.cpp root_cause_search_test.cpp start_time_test.cpp
          gradual_validation_test.cpp
  LIBS rvp_forensics HOST_ONLY)
