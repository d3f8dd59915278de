# ArduPilot DataFlash (.bin) importer: dataflash_reader (the binary format) and ardupilot_*
# (messages -> ImportedFlight). Included by CMakeLists.txt.
add_library(rvp_importer_dataflash STATIC
  ${CMAKE_CURRENT_LIST_DIR}/dataflash_reader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ardupilot_streams.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ardupilot_events.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ardupilot_ticks.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ardupilot_import.cpp)
target_include_directories(rvp_importer_dataflash PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(rvp_importer_dataflash PUBLIC rvp_importers_common rvp_core PRIVATE rvp_warnings)
