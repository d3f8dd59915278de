# core/logger: sources are added to rvp_core with target_sources(rvp_core PRIVATE ...).
