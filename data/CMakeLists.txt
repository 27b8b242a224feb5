# easel_data: volumes, meshes, images, scenes, file readers, procedural phantoms (GL-free).
# VTK is included only by files under io/.
add_library(easel_data
  volume.cpp
  joint_histogram.cpp
  value_gradient_histogram.cpp
  channels.cpp
  camera.cpp
  image.cpp
  file_replace.cpp
  host_memory.cpp
  standard_views.cpp
  deemphasis.cpp
  volume_report.cpp
  histogram.cpp
  histogram_cache.cpp
  histogram_format.cpp
  volume_histograms.cpp
  suggest.cpp
)
target_include_directories(easel_data PUBLIC ${EASEL_ROOT})
target_link_libraries(easel_data PUBLIC glm::glm)
easel_warnings(easel_data)
add_subdirectory(io)
add_subdirectory(phantom)
add_subdirectory(json)
add_subdirectory(geometry)
add_subdirectory(scene)
