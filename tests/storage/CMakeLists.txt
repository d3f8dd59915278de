# tests for storage/
