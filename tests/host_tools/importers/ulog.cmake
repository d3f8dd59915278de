# tests for the PX4 ULog importer (host_tools/importers/ulog.cmake).
rvp_add_gtest(host_tools_importers_ulog_reader_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/ulog_reader_test.cpp
  LIBS rvp_importer_ulog rvp_warnings HOST_ONLY)
rvp_add_gtest(host_tools_importers_ulog_import_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/ulog_import_test.cpp
  LIBS rvp_importer_ulog rvp_logfile rvp_fieldsim rvp_warnings HOST_ONLY)
target_compile_definitions(host_tools_importers_ulog_import_test PRIVATE RVP_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/scenarios")
