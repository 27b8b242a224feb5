# easel_fusion_bsp: the volumes' boxes, convex cells and the BSP over them (GL-free).
add_library(easel_fusion_bsp STATIC
  oriented_box.cpp
  convex_polyhedron.cpp
  polyhedron_split.cpp
  bsp_tree.cpp
)
target_include_directories(easel_fusion_bsp PUBLIC ${EASEL_ROOT})
target_link_libraries(easel_fusion_bsp PUBLIC easel_data glm::glm)
easel_warnings(easel_fusion_bsp)

# easel_fusion_bsp_oracle: the exact union volume, a test oracle kept out of the renderer's
# library (its own clipper shares no code with the cells; it uses only OrientedBox's fields).
add_library(easel_fusion_bsp_oracle STATIC union_volume.cpp)
target_link_libraries(easel_fusion_bsp_oracle PUBLIC easel_fusion_bsp)
easel_warnings(easel_fusion_bsp_oracle)
