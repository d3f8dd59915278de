# tests for platform/linux
find_package(Threads REQUIRED)
rvp_add_gtest(platform_linux_file_block_device_test SOURCES file_block_device_test.cpp
  LIBS rvp_platform_linux rvp_storage rvp_warnings)
rvp_add_gtest(platform_linux_writer_thread_test SOURCES writer_thread_test.cpp
  LIBS rvp_platform_linux rvp_storage rvp_warnings Threads::Threads HOST_ONLY LABELS stress tsan)
