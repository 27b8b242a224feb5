# DICOM series through vtk-dicom (GDCM decodes the compressed transfer syntaxes).
target_sources(easel_data PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/dicom_series.cpp   # listDicomSeries, loadDicomSeries
  ${CMAKE_CURRENT_LIST_DIR}/dicom_scan.cpp     # series in a directory (vtkDICOMDirectory)
  ${CMAKE_CURRENT_LIST_DIR}/dicom_slice_file.cpp # one file: header, then pixels (vtkDICOMReader)
  ${CMAKE_CURRENT_LIST_DIR}/dicom_meta_check.cpp # group 0002 checked before GDCM can see it
  ${CMAKE_CURRENT_LIST_DIR}/dicom_geometry.cpp # slice order, voxelToWorld, refusals (no VTK)
  ${CMAKE_CURRENT_LIST_DIR}/dicom_pixels.cpp   # stored values into a Volume (no VTK)
  ${CMAKE_CURRENT_LIST_DIR}/dicom_dual_energy.cpp # two series at two KVPs as two channels
  ${CMAKE_CURRENT_LIST_DIR}/gdcm_messages.cpp  # GDCM's trace into warnings, not stderr
)
# GDCM itself only for its trace streams (libgdcm-dev; vtk-dicom links the rest).
find_path(EASEL_GDCM_INCLUDE_DIR gdcmTrace.h PATH_SUFFIXES gdcm-3.0 REQUIRED)
find_library(EASEL_GDCM_COMMON gdcmCommon REQUIRED)
target_include_directories(easel_data SYSTEM PRIVATE ${EASEL_GDCM_INCLUDE_DIR})
target_link_libraries(easel_data PRIVATE ${EASEL_GDCM_COMMON})
