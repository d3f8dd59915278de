# core/proto: allocation-free protobuf wire-format encoder for the proto/log.proto records.
target_sources(rvp_core PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/wire_writer.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/log_encoder.cpp)
