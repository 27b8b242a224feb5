# DICOM series through vtk-dicom (GDCM decodes the compressed transfer syntaxes).
target_sources(easel_data PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/dicom_series.cpp   # listDicomSeries, loadDicomSeries
  ${CMAKE_CURRENT_LIST_DIR}/dicom_scan.cpp     # series in a directory (vtkDICOMDirectory)
  ${CMAKE_CURRENT_LIST_DIR}/dicom_slice_file.cpp # one file: header, then pixels (vtkDICOMReader)
  ${CMAKE_CURRENT_LIST_DIR}/dicom_geometry.cpp # slice order, voxelToWorld, refusals (no VTK)
  ${CMAKE_CURRENT_LIST_DIR}/dicom_pixels.cpp   # stored values into a Volume (no VTK)
  ${CMAKE_CURRENT_LIST_DIR}/dicom_dual_energy.cpp # two series at two KVPs as two channels
)
