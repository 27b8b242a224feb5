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

# Vessel shifts: lattice helpers, tuning on cylinders of known contrast, coarse-to-fine against
# exhaustive, progress and cancel, the disk cache, the shift tables, the job's checks (no GL).
easel_add_test(NAME easel_vessel_shift_tests SOURCES vessel_shift_test.cpp
  LIBS easel_reference LABELS unit)

# Sato vesselness: derivative kernels, the closed-form eigenvalues against Jacobi iteration, the
# measures, and analytic cylinders, sheets and balls (widths, rotation, polarity). No GL.
easel_add_test(NAME easel_vesselness_tests
  SOURCES vesselness_test.cpp vesselness_shapes_test.cpp
  LIBS easel_classify LABELS unit)

# Hessian eigenvalues on the CTA aorta crop (shared data) against scikit-image's, run in the same
# test through /usr/bin/python3 (tests/peers/skimage_hessian.py; python3-skimage). No GL.
easel_add_test(NAME easel_vesselness_data_tests SOURCES vesselness_data_test.cpp
  LIBS easel_classify easel_data nlohmann_json::nlohmann_json LABELS data)

# Material separability against ground truth: known answers, faults, and iodine versus bone on the
# dual-energy phantom for the best 1D and 2D functions and the shipped scenes/tf/dect-*.json.
easel_add_test(NAME easel_separability_tests SOURCES material_separability_test.cpp
  LIBS easel_classify LABELS unit)

# Vessel visibility and lumen metrics (centreline rays, lumen masks) on analytic opacity fields.
easel_add_test(NAME easel_vessel_metrics_tests SOURCES vessel_metrics_test.cpp
  LIBS easel_classify LABELS unit)

# Vessel shifts on the procedural vessel tree (ground-truth centrelines, radii and contrast):
# shifts against the contrast falloff, visibility and apparent lumen diameter per branch (CPU).
easel_add_test(NAME easel_vessel_phantom_tests SOURCES vessel_phantom_test.cpp
  LIBS easel_reference LABELS unit)

# Vessel shifts on the GPU against the CPU reference; their shader keys; goldens of the vessel
# tree with the narrow widget alone, shifted, and coloured by shift.
easel_add_test(NAME easel_vessel_gpu_tests
  SOURCES vessel_gpu_test.cpp ${CMAKE_SOURCE_DIR}/tests/raycast/gpu_fixture.cpp
  LIBS easel_renderer LABELS gpu)

# Vessel shifts on the CT angiography crop (shared data) against its lumen masks; goldens.
easel_add_test(NAME easel_vessel_data_tests
  SOURCES vessel_data_test.cpp ${CMAKE_SOURCE_DIR}/tests/raycast/gpu_fixture.cpp
  LIBS easel_renderer LABELS data)
