# data/scene sources (part of easel_data): scene types, JSON scene files. nlohmann-json stays
# in the .cpp files (it is slow to compile), never in scene.h.
target_sources(easel_data PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/reconstruction.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scene.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scene_parse.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scene_write.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scene_mesh.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/vessel_settings.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/atlas_settings.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/clipping.cpp
)
