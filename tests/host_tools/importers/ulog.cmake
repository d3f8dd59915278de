# tests for the PX4 ULog importer (host_tools/importers/ulog.cmake).
rvp_add_gtest(host_tools_importers_ulog_reader_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/ulog_reader_test.cpp
  LIBS rvp_importer_ulog rvp_warnings HOST_ONLY)
rvp_add_gtest(host_tools_importers_ulog_import_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/ulog_import_test.cpp
  LIBS rvp_importer_ulog rvp_logfile rvp_fieldsim rvp_warnings HOST_ONLY)
if(TARGET host_tools_importers_ulog_import_test)
  target_compile_definitions(host_tools_importers_ulog_import_test PRIVATE RVP_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/scenarios")
endif()
# The CLI path of `rvplayer import px4` on the quad_square fixture.
if(TARGET host_tools_importers_ulog_import_test AND TARGET rvplayer)
  add_test(NAME host_tools_import_px4_cli
    COMMAND sh ${CMAKE_CURRENT_LIST_DIR}/ulog_cli_test.sh $<TARGET_FILE:rvplayer>
            $<TARGET_FILE:host_tools_importers_ulog_import_test> ${CMAKE_SOURCE_DIR}/scenarios
            ${CMAKE_CURRENT_BINARY_DIR}/ulog_cli_work)
endif()
