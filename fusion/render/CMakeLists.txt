# easel_fusion_cpu: the fused job, visible extents, the per-sample mix, the brute-force CPU
# reference and the mesh hit test (GL-free). easel_fusion: the GPU side (BSP raycaster, mesh
# pass, image-level intermixing baseline, scene setup).
add_library(easel_fusion_cpu fused_job.cpp visible_boxes.cpp mesh_hit.cpp fused_sample.cpp
            fused_reference.cpp fused_shader_key.cpp region_tiles.cpp)
target_include_directories(easel_fusion_cpu PUBLIC ${EASEL_ROOT})
target_link_libraries(easel_fusion_cpu PUBLIC easel_fusion_bsp easel_reference easel_tf easel_data)
easel_warnings(easel_fusion_cpu)

add_library(easel_fusion fused_raycaster.cpp fused_volume_uploads.cpp flat_triangles.cpp
            mesh_pass.cpp image_intermix.cpp fused_frame.cpp)
target_link_libraries(easel_fusion PUBLIC easel_fusion_cpu easel_renderer)
easel_warnings(easel_fusion)
