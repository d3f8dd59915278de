# host_tools/forensics: root-cause analysis (paper §IV): NSGA-II what-if search for non-spoofing
# attacks, state computation graphs + gradual validation for spoofing, start-time analysis,
# baselines. Host only.
add_library(rvp_forensics STATIC
  nsga2.cpp
  root_cause_search.cpp
  start_time.cpp
  state_computation_graph.cpp
  gradual_validation.cpp
)
target_include_directories(rvp_forensics PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(rvp_forensics PRIVATE rvp_warnings)
find_package(Threads REQUIRED)
target_link_libraries(rvp_forensics PUBLIC Threads::Threads)

# The diagnosis procedure over the real replayer (separate so the algorithms above stay testable
# without it).
add_library(rvp_diagnosis STATIC diagnosis.cpp side_slip.cpp state_replay.cpp software_sensor_baseline.cpp mayday_baseline.cpp)
target_link_libraries(rvp_diagnosis PUBLIC rvp_forensics rvp_replay PRIVATE rvp_warnings)
