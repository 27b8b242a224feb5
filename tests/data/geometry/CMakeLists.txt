# tests/data/geometry: meshes derived from meshes (tubes around polylines, rotation-minimising
# frames, vertex normals), on inputs built in memory: label unit.
easel_add_test(NAME easel_geometry_tests
  SOURCES tube_mesh_test.cpp curve_frames_test.cpp
  LABELS unit)
