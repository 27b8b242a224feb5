# data/io: the only place VTK and vtk-dicom are included.
target_link_libraries(easel_data PRIVATE ${VTK_LIBRARIES} VTK::DICOM PkgConfig::OIIO)
include(${CMAKE_CURRENT_SOURCE_DIR}/readers.cmake)   # volume + mesh files, images
include(${CMAKE_CURRENT_SOURCE_DIR}/dicom.cmake)     # DICOM series
