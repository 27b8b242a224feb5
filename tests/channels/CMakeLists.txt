# tests/channels: multi-channel volumes and transfer functions over two channels (dual-energy CT,
# co-registered MR contrasts).

# Scenes with channels, the channels a frame draws, the job's checks, the reference's two-channel
# sample against a known answer, and iodine against bone on the dual-energy phantom with
# standard and boundary-aware reconstruction (CPU reference, no GL).
easel_add_test(NAME easel_channels_frame_tests
  SOURCES two_channel_frame_test.cpp dect_reconstruction_test.cpp
  LIBS easel_renderer LABELS unit)

# The GPU against the CPU reference over two channels (both layouts, every kernel, table and
# analytic, conditions, boundary-aware); goldens of the dual-energy phantom.
easel_add_test(NAME easel_channels_gpu_tests
  SOURCES two_channel_gpu_test.cpp ${CMAKE_SOURCE_DIR}/tests/raycast/gpu_fixture.cpp
  LIBS easel_renderer LABELS gpu)

# The stroke T1/T2/FLAIR set (shared data) as one three-channel volume.
easel_add_test(NAME easel_channels_data_tests
  SOURCES mr_multicontrast_test.cpp ${CMAKE_SOURCE_DIR}/tests/raycast/gpu_fixture.cpp
  LIBS easel_renderer LABELS data)
