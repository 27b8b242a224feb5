# renderer/raycast: the single-volume GPU raycaster (part of easel_renderer).
target_sources(easel_renderer PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/shader_key.cpp
  ${CMAKE_CURRENT_LIST_DIR}/volume_texture.cpp
  ${CMAKE_CURRENT_LIST_DIR}/tf_upload.cpp
  ${CMAKE_CURRENT_LIST_DIR}/condition_upload.cpp
  ${CMAKE_CURRENT_LIST_DIR}/boundary_upload.cpp
  ${CMAKE_CURRENT_LIST_DIR}/shift_upload.cpp
  ${CMAKE_CURRENT_LIST_DIR}/field_texture.cpp
  ${CMAKE_CURRENT_LIST_DIR}/roi_upload.cpp
  ${CMAKE_CURRENT_LIST_DIR}/frame_output.cpp
  ${CMAKE_CURRENT_LIST_DIR}/gpu_raycaster.cpp
  ${CMAKE_CURRENT_LIST_DIR}/probe.cpp)
target_link_libraries(easel_renderer PUBLIC easel_reference)
