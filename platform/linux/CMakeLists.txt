# platform/linux: POSIX HAL (host and Cortex-A7).
add_library(rvp_platform_linux STATIC assert_handler.cpp)
target_link_libraries(rvp_platform_linux PUBLIC rvp_core rvp_storage PRIVATE rvp_warnings)
