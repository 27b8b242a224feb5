# The A-buffer's CPU reference against closed forms: fragment lists, depth complexity, the
# hybrid composite, truncation (no GL).
easel_add_test(NAME easel_abuffer_cpu_tests
  SOURCES abuffer_reference_test.cpp fragment_list_test.cpp depth_complexity_test.cpp
          abuffer_clipping_test.cpp
  LIBS easel_abuffer_cpu LABELS unit)

# The GPU A-buffer (static, ppAO, ppDP, ppAO+ppDP) against the reference and closed forms.
easel_add_test(NAME easel_abuffer_gpu_tests
  SOURCES abuffer_gpu_test.cpp abuffer_clipping_gpu_test.cpp
          ${CMAKE_SOURCE_DIR}/tests/raycast/gpu_fixture.cpp
  LIBS easel_abuffer LABELS gpu)

# Tracts as translucent tubes through their b0 volume, against the reference (shared data).
easel_add_test(NAME easel_abuffer_data_tests
  SOURCES abuffer_data_test.cpp ${CMAKE_SOURCE_DIR}/tests/raycast/gpu_fixture.cpp
  LIBS easel_abuffer LABELS data)
