include(${CMAKE_CURRENT_SOURCE_DIR}/dataflash.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/ulog.cmake OPTIONAL)
