# tests for core/proto. Encoder tests without libprotobuf run on the host and on the Cortex-A7;
# the tests that hold the encoder to libprotobuf are host only.
rvp_add_gtest(proto_wire_writer_test SOURCES wire_writer_test.cpp LIBS rvp_core)
rvp_add_gtest(proto_log_encoder_test SOURCES log_encoder_test.cpp LIBS rvp_core)
rvp_add_gtest(proto_libprotobuf_match_test SOURCES libprotobuf_match_test.cpp
  LIBS rvp_core rvp_proto_host HOST_ONLY)
