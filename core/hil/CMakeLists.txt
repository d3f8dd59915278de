# core/hil: hardware-in-the-loop playback shared by the M4 image, the Linux firmware build and
# host tools: parsers of sensors.bin / hil_inputs.bin (outside bytes), the prefetch feed and the
# autopilot+logger vehicle step.
target_sources(rvp_core PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/sensor_stream_reader.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/hil_inputs_format.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/hil_inputs_reader.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/hil_vehicle.cpp)
