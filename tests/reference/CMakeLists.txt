easel_add_test(NAME easel_reference_tests
  SOURCES reconstruct_test.cpp opacity_test.cpp reference_raycaster_test.cpp truth_render_test.cpp
          clipping_reference_test.cpp
  LIBS easel_reference
  LABELS unit)
