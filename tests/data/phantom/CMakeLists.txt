# tests/data/phantom
