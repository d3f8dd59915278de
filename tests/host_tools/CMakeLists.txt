# tests for host_tools/ (host only).
add_subdirectory(fieldsim)
add_subdirectory(replay)
add_subdirectory(forensics)
add_subdirectory(sysid)
add_subdirectory(logfile)
add_subdirectory(offload)
add_subdirectory(importers)
