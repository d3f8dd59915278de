# host_tools/report: report building blocks (SVG plots). Host only.
add_library(rvp_report STATIC svg_plot.cpp)
target_include_directories(rvp_report PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(rvp_report PRIVATE rvp_warnings)

# The diagnosis report (rvplayer diagnose): report.json + self-contained report.html.
add_library(rvp_diagnosis_report STATIC diagnosis_report.cpp)
target_link_libraries(rvp_diagnosis_report PUBLIC rvp_diagnosis rvp_report PRIVATE rvp_warnings)
