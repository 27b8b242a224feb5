# tests/data/scene
