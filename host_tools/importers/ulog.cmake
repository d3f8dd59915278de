# PX4 ULog importer (.ulg -> ImportedFlight): the ULog reader, the PX4 -> ArduPilot parameter and
# mode tables, the topic mapping. Included by host_tools/importers/CMakeLists.txt.
add_library(rvp_importer_ulog STATIC
  ${CMAKE_CURRENT_LIST_DIR}/ulog_reader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/px4_series.cpp
  ${CMAKE_CURRENT_LIST_DIR}/px4_param_map.cpp
  ${CMAKE_CURRENT_LIST_DIR}/px4_mode_map.cpp
  ${CMAKE_CURRENT_LIST_DIR}/px4_events.cpp
  ${CMAKE_CURRENT_LIST_DIR}/px4_import.cpp
  ${CMAKE_CURRENT_LIST_DIR}/px4_import_report.cpp)
target_link_libraries(rvp_importer_ulog PUBLIC rvp_importers_common PRIVATE rvp_warnings)
