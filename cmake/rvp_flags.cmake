# Flags shared by every target. The determinism rules (DESIGN.md §5) apply to the whole tree, not
# only to core/: core headers are inlined into host tools and tests, and an inlined model step
# compiled with contraction would give different bits from the one the vehicle ran.
# -fno-math-errno: lets GCC emit __builtin_sqrtf as one vsqrt.f32/sqrtss with no libm sqrtf call
# for negative inputs (core/math/basic.hpp). No effect on IEEE results.
add_compile_options(-ffp-contract=off -fno-fast-math -fno-math-errno)
add_compile_definitions(EIGEN_DONT_VECTORIZE EIGEN_MPL2_ONLY)

if(RVP_SANITIZE AND RVP_IS_HOST)
  string(REPLACE ";" "," _rvp_san "${RVP_SANITIZE}")
  add_compile_options(-fsanitize=${_rvp_san} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${_rvp_san})
  if("undefined" IN_LIST RVP_SANITIZE)
    # UBSan's vptr check needs RTTI, which core/ hal/ storage/ platform/ are built without by design.
    add_compile_options(-fno-sanitize=vptr)
    add_link_options(-fno-sanitize=vptr)
  endif()
endif()

# Eigen is header-only: use the Debian headers directly on every target (find_package would look
# inside the cross sysroot). SYSTEM so that our warning set does not apply to it.
find_path(RVP_EIGEN_INCLUDE_DIR Eigen/Core PATHS /usr/include/eigen3 NO_CMAKE_FIND_ROOT_PATH NO_DEFAULT_PATH)
if(NOT RVP_EIGEN_INCLUDE_DIR)
  message(FATAL_ERROR "Eigen headers not found in /usr/include/eigen3: run scripts/bootstrap.sh")
endif()
add_library(rvp_eigen INTERFACE)
target_include_directories(rvp_eigen SYSTEM INTERFACE ${RVP_EIGEN_INCLUDE_DIR})

# Our warning set (STYLE.md §10). Applied to our own targets only.
add_library(rvp_warnings INTERFACE)
target_compile_options(rvp_warnings INTERFACE
  -Wall -Wextra -Wconversion -Wsign-conversion -Wdouble-promotion -Wfloat-equal -Wswitch-enum
  -Wundef -Wcast-align -Wnon-virtual-dtor
  $<$<COMPILE_LANGUAGE:CXX>:-Wold-style-cast>)

# Embedded-style code (core, hal, storage, platform): no exceptions, no RTTI on every target, so
# the host tests exercise the code that ships.
add_library(rvp_embedded_flags INTERFACE)
target_compile_options(rvp_embedded_flags INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti>)
