# easel_abuffer_cpu: the hybrid job, fragment lists, depth complexity and the CPU reference of
# the A-buffer (GL-free).
add_library(easel_abuffer_cpu hybrid_job.cpp fragment_list.cpp abuffer_reference.cpp
            depth_complexity.cpp abuffer_options.cpp proxy_boxes.cpp)
target_include_directories(easel_abuffer_cpu PUBLIC ${EASEL_ROOT})
target_link_libraries(easel_abuffer_cpu PUBLIC easel_fusion_cpu)
easel_warnings(easel_abuffer_cpu)

# easel_abuffer (GPU): added below
# The GPU A-buffer: build, pixel buckets, resolve programs (static, ppAO, ppDP).
add_library(easel_abuffer fragment_pool.cpp hybrid_frame.cpp abuffer_build.cpp pixel_buckets.cpp
            resolve_shader_key.cpp abuffer_renderer.cpp)
target_link_libraries(easel_abuffer PUBLIC easel_abuffer_cpu easel_fusion)
easel_warnings(easel_abuffer)
