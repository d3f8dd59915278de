# storage/: crash-safe log-structured append store on hal::BlockDevice (SPEC.md, DESIGN.md).
# No heap, no exceptions, no RTTI, no OS calls: builds for every target.
add_library(rvp_storage STATIC
  crc32.cpp
  sector_format.cpp
  log_scan.cpp
  log_store.cpp
  log_reader.cpp
  ram_block_device.cpp
  offload_protocol.cpp
  offload_server.cpp)
target_include_directories(rvp_storage PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(rvp_storage PUBLIC rvp_core PRIVATE rvp_warnings rvp_embedded_flags)
