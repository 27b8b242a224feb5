# easel_registration (GL-free): atlas-to-patient registration (affine pre-alignment, Demons,
# Morphons) and the lattice operations they share.
add_library(easel_registration displacement_field.cpp registration_grid.cpp)
target_include_directories(easel_registration PUBLIC ${EASEL_ROOT})
target_link_libraries(easel_registration PUBLIC easel_classify Threads::Threads)
easel_warnings(easel_registration)
target_sources(easel_registration PRIVATE affine_alignment.cpp demons.cpp registration.cpp)
target_sources(easel_registration PRIVATE quadrature_filters.cpp morphons.cpp)
# From a scene's atlas to the distances of its regions of interest; transforms as files.
target_sources(easel_registration PRIVATE atlas_roi.cpp transform_file.cpp)
