easel_add_test(NAME easel_golden_tests
  SOURCES ../raycast/gpu_fixture.cpp golden_render_test.cpp
  LIBS easel_renderer
  LABELS gpu)
easel_add_test(NAME easel_real_data_render_tests
  SOURCES ../raycast/gpu_fixture.cpp real_data_render_test.cpp
  LIBS easel_renderer
  LABELS data)
