# proto/: the single source of truth for every on-disk and on-wire message. On the host, libprotobuf
# code is generated from every .proto here (rvp_proto_host). Targets encode with core/proto instead.
find_package(Protobuf REQUIRED)
file(GLOB RVP_PROTO_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.proto)
add_library(rvp_proto_host STATIC)
target_sources(rvp_proto_host PRIVATE ${RVP_PROTO_FILES})
protobuf_generate(TARGET rvp_proto_host LANGUAGE cpp
  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
  PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
target_include_directories(rvp_proto_host PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(rvp_proto_host PUBLIC protobuf::libprotobuf)
