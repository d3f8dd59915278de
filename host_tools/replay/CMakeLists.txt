# host_tools/replay: the replayer (paper Algorithm 1) with what-if policies, the parallel
# executor, and the adapter from on-board logs. Host only.
add_library(rvp_replay STATIC
  replay_event.cpp
  replay_policy.cpp
  recorded_sensors.cpp
  sensor_synthesiser.cpp
  virtual_vehicle.cpp
  controller_variant.cpp
  trace_error.cpp
  whatif_semantics.cpp
  replayer.cpp
  replay_executor.cpp
  log_replay_input.cpp
)
target_include_directories(rvp_replay PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(rvp_replay
  PUBLIC rvp_fieldsim rvp_logfile rvp_core rvp_proto_host rvp_eigen
  PRIVATE rvp_warnings)
find_package(Threads REQUIRED)
target_link_libraries(rvp_replay PUBLIC Threads::Threads)

# Tools around the replayer: a flight with the on-board logger riding along (benchmarks,
# end-to-end tests) and the replay output files (CSV, JSON, SVG).
add_library(rvp_replay_eval STATIC recorded_flight.cpp replay_output.cpp)
target_link_libraries(rvp_replay_eval PUBLIC rvp_replay rvp_onboard_log rvp_report PRIVATE rvp_warnings)
