# tests for core/proto
