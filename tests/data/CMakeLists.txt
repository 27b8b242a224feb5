add_subdirectory(io)
add_subdirectory(dicom)
add_subdirectory(phantom)
add_subdirectory(scene)
