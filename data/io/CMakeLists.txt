# data/io: the only place VTK and vtk-dicom are included.
target_link_libraries(easel_data PRIVATE ${VTK_LIBRARIES} VTK::DICOM PkgConfig::OIIO)
include(${CMAKE_CURRENT_SOURCE_DIR}/readers.cmake)   # volume + mesh files, images
include(${CMAKE_CURRENT_SOURCE_DIR}/dicom.cmake)     # DICOM series
# volume files out (NIfTI)
target_sources(easel_data PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/write_volume.cpp)
# atlas label names (JSON)
target_sources(easel_data PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/label_names.cpp)
