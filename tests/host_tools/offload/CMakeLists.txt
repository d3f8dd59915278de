# tests for host_tools/offload: the CAN log offload, vehicle server <-> host client.
rvp_add_gtest(host_tools_offload_client_test SOURCES offload_client_test.cpp
  LIBS rvp_offload rvp_storage rvp_warnings HOST_ONLY)
