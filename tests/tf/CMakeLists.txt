# tests/tf
