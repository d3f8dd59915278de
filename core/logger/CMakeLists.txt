# core/logger: sources are added to rvp_core with target_sources(rvp_core PRIVATE ...).
# The ring buffer pieces are header-only (templates); the list keeps them visible to IDEs and to
# the header self-containment check of the build.
target_sources(rvp_core PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/spsc_ring.hpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ring_record.hpp
  ${CMAKE_CURRENT_SOURCE_DIR}/priority_ring.hpp)
