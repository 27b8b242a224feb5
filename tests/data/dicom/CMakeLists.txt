# tests/data/dicom: DICOM series loading. Synthetic series are written at test time with
# vtk-dicom's own writer (unit); the shared real studies are read by the data tests.
easel_add_test(NAME easel_dicom_tests
  SOURCES dicom_geometry_test.cpp dicom_pixels_test.cpp dicom_synthetic_test.cpp
          dual_energy_test.cpp synthetic_series.cpp
  LIBS ${VTK_LIBRARIES} VTK::DICOM
  LABELS unit)
easel_add_test(NAME easel_dicom_data_tests
  SOURCES dicom_real_test.cpp
  LIBS ${VTK_LIBRARIES} VTK::DICOM
  LABELS data)
# One build target for both, so that `ninja easel_dicom_tests` leaves nothing stale.
add_dependencies(easel_dicom_tests easel_dicom_data_tests)
