# host_tools/: the rvplayer CLI and its libraries (host only; may use anything below it).
add_subdirectory(fieldsim)
add_subdirectory(report)
add_subdirectory(sysid)
add_subdirectory(logfile)
add_subdirectory(replay)
add_subdirectory(forensics)
add_subdirectory(offload)
add_subdirectory(cli)
