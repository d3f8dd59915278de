# host_tools/fieldsim: the field simulator (truth plants, sensors, environment, scenarios, flight
# runner). Host only.
add_library(rvp_fieldsim STATIC
  noise_stream.hpp
  truth_state.cpp
  wind_field.cpp
  obstacle_map.cpp
  quad_plant.cpp
  rover_plant.cpp
  sensor_suite.cpp
  sphere_fit.cpp
  preflight_calibration.cpp
  scenario_loader.cpp
  sensor_spoofer.cpp
  planned_path.cpp
  accident_detector.cpp
  autopilot_port.cpp
  flight_event.cpp
  flight_runner.cpp
  controller_trace.cpp
  truth_trace_writer.cpp
  profile_trace_writer.cpp
  sensor_stream_writer.cpp
  hil_inputs_writer.cpp
  flight_report.cpp
  flight_recorder.cpp
)
target_include_directories(rvp_fieldsim PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(rvp_fieldsim
  PUBLIC rvp_core rvp_platform_linux rvp_proto_host rvp_eigen
  PRIVATE rvp_warnings)
# Generated protobuf headers are not ours: keep our warning set off them.
target_include_directories(rvp_fieldsim SYSTEM PUBLIC ${CMAKE_BINARY_DIR}/proto)
