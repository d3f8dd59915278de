# tests for core/model
