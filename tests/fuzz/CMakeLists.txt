# libFuzzer targets for every parser of outside bytes (DESIGN.md §6). Built only with
# -DRVP_FUZZ=ON and clang (-fsanitize=fuzzer); run e.g. `./hil_streams_fuzz -max_total_time=60`.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "RVP_FUZZ needs clang (libFuzzer); fuzz targets skipped")
  return()
endif()

# HIL playback input: sensors.bin + hil_inputs.bin (core/hil).
# The parsers' own sources are compiled into the target so that they, not only the harness, get
# the coverage and sanitizer instrumentation (rvp_core is built without it).
add_executable(hil_streams_fuzz hil_streams_fuzz.cpp
  ${CMAKE_SOURCE_DIR}/core/hil/sensor_stream_reader.cpp
  ${CMAKE_SOURCE_DIR}/core/hil/hil_inputs_format.cpp
  ${CMAKE_SOURCE_DIR}/core/hil/hil_inputs_reader.cpp)
target_link_libraries(hil_streams_fuzz PRIVATE rvp_core rvp_platform_linux)
target_compile_options(hil_streams_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(hil_streams_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)

# Scenario files (host_tools/fieldsim/scenario_loader). Corpus: the shipped scenarios/ files, e.g.
# `mkdir corpus && cp ../../../scenarios/*.txtpb corpus/ && ./scenario_loader_fuzz corpus -max_total_time=60`.
add_executable(scenario_loader_fuzz scenario_loader_fuzz.cpp ${CMAKE_SOURCE_DIR}/host_tools/fieldsim/scenario_loader.cpp)
target_link_libraries(scenario_loader_fuzz PRIVATE rvp_proto_host)
target_include_directories(scenario_loader_fuzz PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_options(scenario_loader_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(scenario_loader_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)

# On-board log images (onboard.rvlog: storage recovery + record decode). Corpus: logs written by
# `rvplayer fly --model`, e.g. `mkdir corpus && cp ../../../out/demo/*/onboard.rvlog corpus/`
# (a few KiB each: truncate with `head -c 65536` to keep runs fast).
add_executable(onboard_log_fuzz onboard_log_fuzz.cpp
  ${CMAKE_SOURCE_DIR}/storage/crc32.cpp
  ${CMAKE_SOURCE_DIR}/storage/sector_format.cpp
  ${CMAKE_SOURCE_DIR}/storage/log_scan.cpp
  ${CMAKE_SOURCE_DIR}/storage/log_reader.cpp
  ${CMAKE_SOURCE_DIR}/host_tools/logfile/memory_block_device.cpp
  ${CMAKE_SOURCE_DIR}/host_tools/logfile/log_file.cpp)
target_link_libraries(onboard_log_fuzz PRIVATE rvp_core rvp_proto_host)
target_include_directories(onboard_log_fuzz PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_options(onboard_log_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(onboard_log_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)

# Model files (host_tools/logfile/model_file). Corpus: a byte 0x00 (binary) or 0x01 (text) followed
# by a model of scripts/make_models.sh, e.g. `(printf '\0'; cat /tmp/models/quad.model) > corpus/q`.
add_executable(model_file_fuzz model_file_fuzz.cpp ${CMAKE_SOURCE_DIR}/host_tools/logfile/model_file.cpp)
target_link_libraries(model_file_fuzz PRIVATE rvp_core rvp_proto_host)
target_include_directories(model_file_fuzz PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_options(model_file_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(model_file_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)

# accident.json (host_tools/replay/log_replay_input). Corpus: accident.json files of `rvplayer fly`.
# Its source is compiled into the target (instrumented); rvp_replay supplies the rest of the file's
# dependencies.
add_executable(accident_json_fuzz accident_json_fuzz.cpp ${CMAKE_SOURCE_DIR}/host_tools/replay/log_replay_input.cpp)
target_link_libraries(accident_json_fuzz PRIVATE rvp_replay)
target_compile_options(accident_json_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(accident_json_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)

# CAN offload frames (storage/offload_*, host_tools/offload): a hostile bus into both ends.
add_executable(offload_frames_fuzz offload_frames_fuzz.cpp
  ${CMAKE_SOURCE_DIR}/storage/offload_protocol.cpp
  ${CMAKE_SOURCE_DIR}/storage/offload_server.cpp
  ${CMAKE_SOURCE_DIR}/host_tools/offload/offload_client.cpp
  ${CMAKE_SOURCE_DIR}/host_tools/offload/sector_sink.cpp)
target_link_libraries(offload_frames_fuzz PRIVATE rvp_storage rvp_platform_linux)
target_include_directories(offload_frames_fuzz PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_options(offload_frames_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(offload_frames_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)

# ArduPilot DataFlash logs (host_tools/importers: dataflash_reader + the ardupilot_* import).
# Corpus: any .bin, e.g. one written by the importer test's fixture writer.
add_executable(dataflash_fuzz dataflash_fuzz.cpp
  ${CMAKE_SOURCE_DIR}/host_tools/importers/dataflash_reader.cpp
  ${CMAKE_SOURCE_DIR}/host_tools/importers/ardupilot_streams.cpp
  ${CMAKE_SOURCE_DIR}/host_tools/importers/ardupilot_events.cpp
  ${CMAKE_SOURCE_DIR}/host_tools/importers/ardupilot_ticks.cpp
  ${CMAKE_SOURCE_DIR}/host_tools/importers/ardupilot_import.cpp)
target_link_libraries(dataflash_fuzz PRIVATE rvp_core rvp_platform_linux)
target_include_directories(dataflash_fuzz PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_options(dataflash_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(dataflash_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)

# PX4 ULog files (host_tools/importers: ulog_reader + the px4_* import and its report). Corpus:
# `RVP_ULOG_SEED_DIR=corpus host_tools_importers_ulog_import_test` writes a fieldsim flight as a
# ULog there; cut it, e.g. `head -c 8192 corpus/quad_square.ulg > corpus/q8k && rm corpus/quad_square.ulg`.
add_executable(ulog_fuzz ulog_fuzz.cpp
  ${CMAKE_SOURCE_DIR}/host_tools/importers/ulog_reader.cpp
  ${CMAKE_SOURCE_DIR}/host_tools/importers/px4_series.cpp
  ${CMAKE_SOURCE_DIR}/host_tools/importers/px4_param_map.cpp
  ${CMAKE_SOURCE_DIR}/host_tools/importers/px4_mode_map.cpp
  ${CMAKE_SOURCE_DIR}/host_tools/importers/px4_events.cpp
  ${CMAKE_SOURCE_DIR}/host_tools/importers/px4_import.cpp
  ${CMAKE_SOURCE_DIR}/host_tools/importers/px4_import_report.cpp)
target_link_libraries(ulog_fuzz PRIVATE rvp_core rvp_platform_linux)
target_include_directories(ulog_fuzz PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_options(ulog_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(ulog_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
