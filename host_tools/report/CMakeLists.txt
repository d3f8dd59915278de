# host_tools/report: report building blocks (SVG plots). Host only.
add_library(rvp_report STATIC svg_plot.cpp)
target_include_directories(rvp_report PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(rvp_report PRIVATE rvp_warnings)
