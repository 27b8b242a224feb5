# volume/mesh/image readers
# zlib: compressed MetaImage data is inflated once to prove it complete (VTK's MetaIO prints
# "Uncompress failed" and returns zeros otherwise).
find_package(ZLIB REQUIRED)
target_link_libraries(easel_data PRIVATE ZLIB::ZLIB)
# minizip: TRX streamline files are zip archives (stored or deflated entries).
target_link_libraries(easel_data PRIVATE PkgConfig::MINIZIP)
target_sources(easel_data PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/file_checks.cpp
  ${CMAKE_CURRENT_LIST_DIR}/header_text.cpp
  ${CMAKE_CURRENT_LIST_DIR}/vtk_messages.cpp
  ${CMAKE_CURRENT_LIST_DIR}/vtk_image_convert.cpp
  ${CMAKE_CURRENT_LIST_DIR}/load_volume.cpp
  ${CMAKE_CURRENT_LIST_DIR}/load_channels.cpp
  ${CMAKE_CURRENT_LIST_DIR}/vtk_image_files.cpp
  ${CMAKE_CURRENT_LIST_DIR}/legacy_vtk_check.cpp
  ${CMAKE_CURRENT_LIST_DIR}/legacy_polydata_check.cpp
  ${CMAKE_CURRENT_LIST_DIR}/vtk_xml_check.cpp
  ${CMAKE_CURRENT_LIST_DIR}/nifti_header_check.cpp
  ${CMAKE_CURRENT_LIST_DIR}/obj_check.cpp
  ${CMAKE_CURRENT_LIST_DIR}/metaimage_header.cpp
  ${CMAKE_CURRENT_LIST_DIR}/metaimage_file.cpp
  ${CMAKE_CURRENT_LIST_DIR}/nrrd_header.cpp
  ${CMAKE_CURRENT_LIST_DIR}/nrrd_file.cpp
  ${CMAKE_CURRENT_LIST_DIR}/nifti_geometry.cpp
  ${CMAKE_CURRENT_LIST_DIR}/nifti_file.cpp
  ${CMAKE_CURRENT_LIST_DIR}/load_mesh.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mesh_file_checks.cpp
  ${CMAKE_CURRENT_LIST_DIR}/zip_archive.cpp
  ${CMAKE_CURRENT_LIST_DIR}/trx_entries.cpp
  ${CMAKE_CURRENT_LIST_DIR}/trx_header.cpp
  ${CMAKE_CURRENT_LIST_DIR}/trx_file.cpp
  ${CMAKE_CURRENT_LIST_DIR}/label_surface.cpp
  ${CMAKE_CURRENT_LIST_DIR}/image_file.cpp
)
