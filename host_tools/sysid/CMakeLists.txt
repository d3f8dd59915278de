# host_tools/sysid: grey-box system identification of the on-board models from profile traces,
# E_max profiling and the model file (proto/model.proto). Host only.
add_library(rvp_sysid STATIC
  profile_trace.cpp
  signal_filter.cpp
  measured_derivative.cpp
  lagged_commands.cpp
  least_squares.cpp
  identification.cpp
  model_evaluation.cpp
  model_file.cpp
  sysid_run.cpp
)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
target_include_directories(rvp_sysid PUBLIC ${CMAKE_SOURCE_DIR})
target_include_directories(rvp_sysid SYSTEM PUBLIC ${CMAKE_BINARY_DIR}/proto)
target_link_libraries(rvp_sysid
  PUBLIC rvp_core rvp_proto_host rvp_eigen rvp_report
  PRIVATE rvp_warnings OpenSSL::Crypto)
