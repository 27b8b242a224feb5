easel_add_test(NAME easel_raycast_cpu_tests
  SOURCES skip_grid_test.cpp shader_key_test.cpp
  LIBS easel_renderer
  LABELS unit)
easel_add_test(NAME easel_raycast_gpu_tests
  SOURCES gpu_fixture.cpp probe_test.cpp gpu_vs_reference_test.cpp skipping_test.cpp
          tf_modes_test.cpp clipping_gpu_test.cpp
  LIBS easel_renderer
  LABELS gpu)
