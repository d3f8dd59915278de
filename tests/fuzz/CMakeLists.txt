# libFuzzer targets for every parser of outside bytes (DESIGN.md §6). Built only with
# -DRVP_FUZZ=ON and clang (-fsanitize=fuzzer); run e.g. `./hil_streams_fuzz -max_total_time=60`.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "RVP_FUZZ needs clang (libFuzzer); fuzz targets skipped")
  return()
endif()

# rvp_fuzz_target(NAME LIBS lib... SOURCES src...): a libFuzzer target. The parsers' own sources
# are compiled into it, not only the harness, so that they get the coverage and sanitizer
# instrumentation (the rvp_* libraries are built without it). UBSan's vptr check is off: it needs
# the type info of every polymorphic class, and core/storage/platform are built without RTTI
# (rvp_embedded_flags), so a call through e.g. a RamBlockDevice of rvp_storage was reported as a
# call on an object of the wrong type on every input (offload_frames_fuzz could not run at all).
# -fno-sanitize-recover as in the RVP_SANITIZE builds: a UBSan report is a crash with its input
# saved, not a line in the output that the run goes on past.
function(rvp_fuzz_target name)
  cmake_parse_arguments(F "" "" "LIBS;SOURCES" ${ARGN})
  add_executable(${name} ${F_SOURCES})
  target_link_libraries(${name} PRIVATE ${F_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize=vptr
                                          -fno-sanitize-recover=all)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize=vptr)
endfunction()

# HIL playback input: sensors.bin + hil_inputs.bin (core/hil).
rvp_fuzz_target(hil_streams_fuzz LIBS rvp_core rvp_platform_linux SOURCES hil_streams_fuzz.cpp
  ${CMAKE_SOURCE_DIR}/core/hil/sensor_stream_reader.cpp
  ${CMAKE_SOURCE_DIR}/core/hil/hil_inputs_format.cpp
  ${CMAKE_SOURCE_DIR}/core/hil/hil_inputs_reader.cpp)

# Scenario files (host_tools/fieldsim/scenario_loader). Corpus: the shipped scenarios/ files, e.g.
# `mkdir corpus && cp ../../../scenarios/*.txtpb corpus/ && ./scenario_loader_fuzz corpus -max_total_time=60`.
rvp_fuzz_target(scenario_loader_fuzz LIBS rvp_proto_host SOURCES scenario_loader_fuzz.cpp ${CMAKE_SOURCE_DIR}/host_tools/fieldsim/scenario_loader.cpp)

# On-board log images (onboard.rvlog: storage recovery + record decode). Corpus: logs written by
# `rvplayer fly --model`, e.g. `mkdir corpus && cp ../../../out/demo/*/onboard.rvlog corpus/`
# (a few KiB each: truncate with `head -c 65536` to keep runs fast).
rvp_fuzz_target(onboard_log_fuzz LIBS rvp_core rvp_proto_host SOURCES onboard_log_fuzz.cpp
  ${CMAKE_SOURCE_DIR}/storage/crc32.cpp
  ${CMAKE_SOURCE_DIR}/storage/sector_format.cpp
  ${CMAKE_SOURCE_DIR}/storage/log_scan.cpp
  ${CMAKE_SOURCE_DIR}/storage/log_reader.cpp
  ${CMAKE_SOURCE_DIR}/host_tools/logfile/memory_block_device.cpp
  ${CMAKE_SOURCE_DIR}/host_tools/logfile/log_file.cpp)

# Model files (host_tools/logfile/model_file). Corpus: a byte 0x00 (binary) or 0x01 (text) followed
# by a model of scripts/make_models.sh, e.g. `(printf '\0'; cat /tmp/models/quad.model) > corpus/q`.
rvp_fuzz_target(model_file_fuzz LIBS rvp_core rvp_proto_host SOURCES model_file_fuzz.cpp ${CMAKE_SOURCE_DIR}/host_tools/logfile/model_file.cpp)

# accident.json (host_tools/replay/log_replay_input). Corpus: accident.json files of `rvplayer fly`.
# Its source is compiled into the target (instrumented); rvp_replay supplies the rest of the file's
# dependencies.
rvp_fuzz_target(accident_json_fuzz LIBS rvp_replay SOURCES accident_json_fuzz.cpp ${CMAKE_SOURCE_DIR}/host_tools/replay/log_replay_input.cpp)

# CAN offload frames (storage/offload_*, host_tools/offload): a hostile bus into both ends.
rvp_fuzz_target(offload_frames_fuzz LIBS rvp_storage rvp_platform_linux SOURCES offload_frames_fuzz.cpp
  ${CMAKE_SOURCE_DIR}/storage/offload_protocol.cpp
  ${CMAKE_SOURCE_DIR}/storage/offload_server.cpp
  ${CMAKE_SOURCE_DIR}/host_tools/offload/offload_client.cpp
  ${CMAKE_SOURCE_DIR}/host_tools/offload/sector_sink.cpp)

# ArduPilot DataFlash logs (host_tools/importers: dataflash_reader + the ardupilot_* import).
# Corpus: any .bin, e.g. one written by the importer test's fixture writer.
rvp_fuzz_target(dataflash_fuzz LIBS rvp_core rvp_platform_linux SOURCES dataflash_fuzz.cpp
  ${CMAKE_SOURCE_DIR}/host_tools/importers/dataflash_reader.cpp
  ${CMAKE_SOURCE_DIR}/host_tools/importers/ardupilot_streams.cpp
  ${CMAKE_SOURCE_DIR}/host_tools/importers/ardupilot_events.cpp
  ${CMAKE_SOURCE_DIR}/host_tools/importers/ardupilot_ticks.cpp
  ${CMAKE_SOURCE_DIR}/host_tools/importers/ardupilot_import.cpp)

# PX4 ULog files (host_tools/importers: ulog_reader + the px4_* import and its report). Corpus:
# `RVP_ULOG_SEED_DIR=corpus host_tools_importers_ulog_import_test` writes a fieldsim flight as a
# ULog there; cut it, e.g. `head -c 8192 corpus/quad_square.ulg > corpus/q8k && rm corpus/quad_square.ulg`.
rvp_fuzz_target(ulog_fuzz LIBS rvp_core rvp_platform_linux SOURCES ulog_fuzz.cpp
  ${CMAKE_SOURCE_DIR}/host_tools/importers/ulog_reader.cpp
  ${CMAKE_SOURCE_DIR}/host_tools/importers/px4_series.cpp
  ${CMAKE_SOURCE_DIR}/host_tools/importers/px4_param_map.cpp
  ${CMAKE_SOURCE_DIR}/host_tools/importers/px4_mode_map.cpp
  ${CMAKE_SOURCE_DIR}/host_tools/importers/px4_events.cpp
  ${CMAKE_SOURCE_DIR}/host_tools/importers/px4_import.cpp
  ${CMAKE_SOURCE_DIR}/host_tools/importers/px4_import_report.cpp)
