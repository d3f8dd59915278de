# tests for the ArduPilot DataFlash importer (host_tools/importers/dataflash.cmake).
rvp_add_gtest(host_tools_importers_dataflash_reader_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/dataflash_reader_test.cpp
  LIBS rvp_importer_dataflash rvp_warnings HOST_ONLY)
rvp_add_gtest(host_tools_importers_dataflash_import_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/dataflash_import_test.cpp
  LIBS rvp_importer_dataflash rvp_fieldsim rvp_logfile rvp_warnings HOST_ONLY)
if(TARGET host_tools_importers_dataflash_import_test)
  target_compile_definitions(host_tools_importers_dataflash_import_test PRIVATE
    RVP_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/scenarios")
endif()
# The CLI path of `rvplayer import ardupilot` on the rover fixture (a few seconds).
if(TARGET host_tools_importers_dataflash_import_test AND TARGET rvplayer)
  add_test(NAME host_tools_import_ardupilot_cli
    COMMAND sh ${CMAKE_CURRENT_LIST_DIR}/dataflash_cli_test.sh $<TARGET_FILE:rvplayer>
            $<TARGET_FILE:host_tools_importers_dataflash_import_test> ${CMAKE_SOURCE_DIR}/scenarios
            ${CMAKE_CURRENT_BINARY_DIR}/dataflash_cli_work)
endif()
