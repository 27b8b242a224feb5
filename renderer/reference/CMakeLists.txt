# easel_reference: the CPU reference raycaster (double precision, GL-free).
add_library(easel_reference reconstruct.cpp ray_box.cpp reference_raycaster.cpp sample_shading.cpp
            truth_render.cpp feature_opacity.cpp
            ../render_job.cpp     # the job both renderers share; GL-free
            ../raycast/skip_grid.cpp)  # the min/max grid: GL-free, also used by fusion
target_include_directories(easel_reference PUBLIC ${EASEL_ROOT})
target_link_libraries(easel_reference PUBLIC easel_data easel_tf easel_classify Threads::Threads)
easel_warnings(easel_reference)
