# host_tools/logfile: the on-board log on the host.
#   rvp_logfile      reading logs (load_log), model files, an in-memory block device;
#                    no simulator dependency (the replayer and forensics tools link it).
#   rvp_onboard_log  the on-board logging stack riding along a field-simulator flight.
add_library(rvp_logfile STATIC
  memory_block_device.cpp
  file_image_device.cpp
  log_file.cpp
  model_file.cpp)
target_include_directories(rvp_logfile PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(rvp_logfile PUBLIC rvp_core rvp_storage rvp_proto_host PRIVATE rvp_warnings)

add_library(rvp_onboard_log STATIC onboard_log_sink.cpp)
target_link_libraries(rvp_onboard_log PUBLIC rvp_logfile rvp_fieldsim PRIVATE rvp_warnings)
