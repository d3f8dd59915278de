# tests for host_tools/logfile: the on-board log written along a field-simulator flight and read back.
rvp_add_gtest(host_tools_logfile_onboard_log_test SOURCES onboard_log_test.cpp
  LIBS rvp_onboard_log rvp_fieldsim rvp_warnings HOST_ONLY)
target_compile_definitions(host_tools_logfile_onboard_log_test PRIVATE
  RVP_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/scenarios")
rvp_add_gtest(host_tools_logfile_model_file_test SOURCES model_file_test.cpp
  LIBS rvp_logfile rvp_warnings HOST_ONLY)
rvp_add_gtest(host_tools_logfile_log_silence_test SOURCES log_silence_test.cpp
  LIBS rvp_logfile rvp_warnings HOST_ONLY)
rvp_add_gtest(host_tools_logfile_power_ups_test SOURCES power_ups_test.cpp
  LIBS rvp_logfile rvp_storage rvp_platform_linux rvp_warnings HOST_ONLY)
rvp_add_gtest(host_tools_logfile_file_image_device_test SOURCES file_image_device_test.cpp
  LIBS rvp_logfile rvp_storage rvp_warnings HOST_ONLY)
