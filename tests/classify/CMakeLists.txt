# tests/classify: neighbourhood meta-data and spatial conditions.

# NMD layout, block averages, quantisation, the cache; condition formulas and TF documents; the
# internal-air share and block-size figures on the air-pocket phantom (no GL).
easel_add_test(NAME easel_classify_tests
  SOURCES nmd_test.cpp condition_program_test.cpp conditions_json_test.cpp internal_air_test.cpp
  LIBS easel_classify LABELS unit)

# Spatial conditions on the GPU against the CPU reference; the shader keys they produce; goldens
# of the air-pocket phantom.
easel_add_test(NAME easel_classify_gpu_tests
  SOURCES conditions_gpu_test.cpp conditions_golden_test.cpp conditions_golden.cpp
          ${CMAKE_SOURCE_DIR}/tests/raycast/gpu_fixture.cpp
  LIBS easel_renderer LABELS gpu)

# The same on a real CT angiography crop (shared data).
easel_add_test(NAME easel_classify_data_tests
  SOURCES conditions_data_test.cpp conditions_golden.cpp
          ${CMAKE_SOURCE_DIR}/tests/raycast/gpu_fixture.cpp
  LIBS easel_renderer LABELS data)

# The internal-air share as rendered: composited opacity attributed by ground truth (CPU
# reference, no GL).
easel_add_test(NAME easel_classify_reference_tests SOURCES rendered_air_test.cpp
  LIBS easel_renderer LABELS unit)

# Boundary-aware reconstruction: kernels, features, extremes, and the evaluation on the sinus
# phantom (false shell, interior, images against the labelled phantom); CPU reference, no GL.
easel_add_test(NAME easel_boundary_tests
  SOURCES boundary_aware_test.cpp boundary_phantom_test.cpp
  LIBS easel_renderer LABELS unit)

# Boundary-aware reconstruction on the GPU against the CPU reference; its shader keys; goldens
# of the sinus phantom.
easel_add_test(NAME easel_boundary_gpu_tests
  SOURCES boundary_gpu_test.cpp ${CMAKE_SOURCE_DIR}/tests/raycast/gpu_fixture.cpp
  LIBS easel_renderer LABELS gpu)

# Boundary-aware reconstruction on the head and neck CT (shared data): the false soft-tissue
# shell between air and bone against masks derived from the CT, the interior against trilinear,
# goldens of an axial slab through the sinuses.
easel_add_test(NAME easel_boundary_data_tests
  SOURCES boundary_data_test.cpp ${CMAKE_SOURCE_DIR}/tests/raycast/gpu_fixture.cpp
  LIBS easel_renderer LABELS data)
