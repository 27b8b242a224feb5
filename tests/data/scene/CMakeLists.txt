# tests/data/scene (links easel_tf only to check the example scenes against the real presets)
easel_add_test(NAME easel_scene_tests
  SOURCES json_locator_test.cpp scene_parse_test.cpp scene_errors_test.cpp
          scene_roundtrip_test.cpp scene_file_test.cpp example_scenes_test.cpp
          scene_mesh_test.cpp scene_clipping_test.cpp
  LIBS easel_tf
  LABELS unit)
