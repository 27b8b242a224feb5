# tests/renderer
