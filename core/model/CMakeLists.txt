# core/model: on-board dynamics models, shared by the logger (shadow model) and the replayer.
target_sources(rvp_core PRIVATE quad_model.cpp rover_model.cpp command_lag.cpp identified_model.cpp)
