# tests/registration: atlas registration (classify/registration).

# Affine pre-alignment (moments, mutual information), Demons and registerImages.
easel_add_test(NAME easel_registration_tests SOURCES affine_demons_test.cpp LIBS easel_registration LABELS unit)

# Quadrature filters (local phase) and Morphons.
easel_add_test(NAME easel_morphons_tests SOURCES morphons_test.cpp LIBS easel_registration LABELS unit)

# Regions of interest without GL: distance transform, de-emphasis, region names, transform
# files, the scene's atlas block and the atlas stage on a synthetic atlas.
easel_add_test(NAME easel_roi_tests SOURCES roi_test.cpp LIBS easel_renderer LABELS unit)

# Regions of interest on the GPU against the CPU reference; shader keys; goldens.
easel_add_test(NAME easel_roi_gpu_tests
  SOURCES roi_gpu_test.cpp ${CMAKE_SOURCE_DIR}/tests/raycast/gpu_fixture.cpp
  LIBS easel_renderer LABELS gpu)

# The atlas (shared data): a known deformation registered back by both methods, with and
# without remapped intensities (Dice, field error); the template to a clinical MR (reported).
easel_add_test(NAME easel_atlas_data_tests SOURCES atlas_data_test.cpp
  LIBS easel_renderer LABELS data)
