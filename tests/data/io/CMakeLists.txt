# tests/data/io
