# core/: portable C++17. No OS calls, no exceptions, no RTTI, no heap after init, no libm
# transcendentals (core/math instead). Each subfolder adds its sources to rvp_core.
add_library(rvp_core STATIC build_info.cpp)
target_compile_definitions(rvp_core PRIVATE RVP_VERSION="${PROJECT_VERSION}" RVP_TARGET_NAME="${RVP_TARGET}")
target_include_directories(rvp_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(rvp_core PUBLIC rvp_hal rvp_eigen PRIVATE rvp_warnings rvp_embedded_flags)
target_compile_definitions(rvp_core PUBLIC $<$<NOT:$<BOOL:${RVP_IS_HOST}>>:EIGEN_NO_MALLOC>)

add_subdirectory(math)
add_subdirectory(proto)
add_subdirectory(model)
add_subdirectory(control)
add_subdirectory(logger)
add_subdirectory(hil)
