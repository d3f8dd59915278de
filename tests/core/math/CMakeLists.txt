# tests for core/math
