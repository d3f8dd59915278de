# host_tools/offload: the host's end of the CAN log offload (storage/OFFLOAD.md).
add_library(rvp_offload STATIC
  sector_sink.cpp
  offload_client.cpp)
target_link_libraries(rvp_offload PUBLIC rvp_storage rvp_hal PRIVATE rvp_warnings)
