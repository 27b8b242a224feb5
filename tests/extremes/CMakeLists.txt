# The "extremes" suite (issue 12): every numeric path driven to its edges, GPU against the
# double-precision reference, with finite, bounded and monotone results checked.
easel_add_test(NAME easel_extremes_tests
  SOURCES steps_opacity_test.cpp data_limits_test.cpp geometry_test.cpp
          classifier_sums_test.cpp long_ray_test.cpp
          ${CMAKE_SOURCE_DIR}/tests/raycast/gpu_fixture.cpp
  LIBS easel_renderer
  LABELS gpu)
