# tests for core/logger
