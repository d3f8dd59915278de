# host_tools/replay: the replayer (paper Algorithm 1) with what-if policies, the parallel
# executor, and the adapter from on-board logs. Host only.
add_library(rvp_replay STATIC
  replay_event.cpp
  replay_policy.cpp
  sensor_synthesiser.cpp
  virtual_vehicle.cpp
  controller_variant.cpp
  trace_error.cpp
  replayer.cpp
  replay_executor.cpp
)
target_include_directories(rvp_replay PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(rvp_replay
  PUBLIC rvp_fieldsim rvp_core rvp_proto_host rvp_eigen
  PRIVATE rvp_warnings)
find_package(Threads REQUIRED)
target_link_libraries(rvp_replay PUBLIC Threads::Threads)
