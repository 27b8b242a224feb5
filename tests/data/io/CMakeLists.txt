# tests/data/io: file readers (volumes, meshes, images) and the golden-image support.
# Synthetic files are written by the tests themselves (by hand or with VTK writers): label unit.
# The shared studies are read by a second executable: label data. Building easel_io_tests builds
# both, so one target covers the area.
find_package(ZLIB REQUIRED)

easel_add_test(NAME easel_io_tests
  SOURCES
    io_test_util.cpp
    vtk_test_writers.cpp
    nifti_test.cpp
    nrrd_test.cpp
    metaimage_test.cpp
    vtk_image_test.cpp
    volume_samples.cpp
    volume_errors_test.cpp
    mesh_test.cpp
    image_file_test.cpp
    golden_test.cpp
  LIBS ${VTK_LIBRARIES} ZLIB::ZLIB
  LABELS unit)

# Bytes flipped in the header and voxel data of every volume format, a DICOM slice and every
# mesh format; prints the fault matrix (docs/robustness.md).
easel_add_test(NAME easel_fault_injection_tests
  SOURCES io_test_util.cpp vtk_test_writers.cpp volume_samples.cpp fault_injection_test.cpp
          ../dicom/synthetic_series.cpp
  LIBS ${VTK_LIBRARIES} VTK::DICOM ZLIB::ZLIB
  LABELS unit)

easel_add_test(NAME easel_io_data_tests
  SOURCES real_data_test.cpp
  LABELS data)

add_dependencies(easel_io_tests easel_io_data_tests)

# writeVolume(): NIfTI round trips through loadVolume, the header as written, atomic replacement.
easel_add_test(NAME easel_write_volume_tests
  SOURCES io_test_util.cpp write_volume_test.cpp
  LIBS ${VTK_LIBRARIES} ZLIB::ZLIB
  LABELS unit)

# loadChannels(): NIfTI files written by writeVolume() assembled as one multi-channel volume.
easel_add_test(NAME easel_load_channels_tests
  SOURCES io_test_util.cpp load_channels_test.cpp
  LIBS ZLIB::ZLIB
  LABELS unit)
