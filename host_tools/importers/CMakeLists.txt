# host_tools/importers: other autopilots' logs -> our on-board log (imported_flight.hpp).
add_library(rvp_importers_common STATIC imported_flight.cpp)
target_link_libraries(rvp_importers_common PUBLIC rvp_onboard_log rvp_core PRIVATE rvp_warnings)
# One file per importer, each owning its library (ArduPilot DataFlash, PX4 ULog).
include(${CMAKE_CURRENT_SOURCE_DIR}/dataflash.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/ulog.cmake OPTIONAL)
