# hal/: interfaces only. Header-only; nothing here touches hardware.
add_library(rvp_hal INTERFACE)
target_include_directories(rvp_hal INTERFACE ${CMAKE_SOURCE_DIR})
