# tests for core/proto. Encoder tests without libprotobuf run on the host and on the Cortex-A7;
# the tests that hold the encoder to libprotobuf are host only.
rvp_add_gtest(proto_wire_writer_test SOURCES wire_writer_test.cpp LIBS rvp_core)
rvp_add_gtest(proto_log_encoder_test SOURCES log_encoder_test.cpp LIBS rvp_core)
rvp_add_gtest(proto_libprotobuf_match_test SOURCES libprotobuf_match_test.cpp
  LIBS rvp_core rvp_proto_host HOST_ONLY)
# Decodes the hex vectors of proto/SPEC.md, read from the file itself.
rvp_add_gtest(proto_spec_vectors_test SOURCES spec_vectors_test.cpp
  LIBS rvp_core rvp_proto_host HOST_ONLY)
if(TARGET proto_spec_vectors_test)
  target_compile_definitions(proto_spec_vectors_test PRIVATE
    RVP_PROTO_SPEC_PATH="${CMAKE_SOURCE_DIR}/proto/SPEC.md")
endif()
# The stream of tests/cross/encoder_stream.cpp, decoded with libprotobuf.
rvp_add_gtest(proto_record_stream_test SOURCES record_stream_test.cpp
  LIBS rvp_core rvp_proto_host HOST_ONLY)
