add_subdirectory(bsp)

# The fused CPU reference against closed forms; extents, shader key, mesh hits (no GL).
easel_add_test(NAME easel_fusion_cpu_tests SOURCES fused_reference_test.cpp
  LIBS easel_fusion_cpu LABELS unit)

# The BSP raycaster against the brute-force CPU reference; degenerate scenes, meshes, reuse.
easel_add_test(NAME easel_fusion_gpu_tests
  SOURCES fused_gpu_test.cpp fused_golden_test.cpp fused_clipping_test.cpp
          ${CMAKE_SOURCE_DIR}/tests/raycast/gpu_fixture.cpp
  LIBS easel_fusion LABELS gpu)

# Scene files to fused jobs (no GL).
easel_add_test(NAME easel_fusion_frame_tests SOURCES fused_frame_test.cpp
  LIBS easel_fusion LABELS unit)

# The stroke T1/T2/FLAIR study fused with artificial rigid transforms (shared data).
easel_add_test(NAME easel_fusion_data_tests
  SOURCES stroke_fusion_test.cpp ${CMAKE_SOURCE_DIR}/tests/raycast/gpu_fixture.cpp
  LIBS easel_fusion LABELS data)
