# data/geometry sources (part of easel_data, GL-free, no VTK): meshes derived from meshes:
# tubes around streamlines, rotation-minimising frames, vertex normals.
target_sources(easel_data PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/curve_frames.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/tube_mesh.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/vertex_normals.cpp
)
