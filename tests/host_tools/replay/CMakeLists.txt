# tests for host_tools/replay (host only).
rvp_add_gtest(host_tools_replay_test
  SOURCES replay_policy_test.cpp replayer_test.cpp replay_executor_test.cpp
  LIBS rvp_replay HOST_ONLY)
