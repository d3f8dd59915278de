# tests for host_tools/ (host only).
add_subdirectory(fieldsim)
