# storage/: crash-safe log-structured append store on hal::BlockDevice.
add_library(rvp_storage INTERFACE)
target_link_libraries(rvp_storage INTERFACE rvp_core)
