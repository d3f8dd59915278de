# tests for core/model
rvp_add_gtest(model_test SOURCES model_test.cpp LIBS rvp_core)
