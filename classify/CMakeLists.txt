# easel_classify: neighbourhood meta-data for spatial conditions (GL-free).
add_library(easel_classify nmd.cpp nmd_encoder.cpp nmd_cache.cpp condition_measure.cpp
            boundary_features.cpp boundary_aware.cpp)
target_include_directories(easel_classify PUBLIC ${EASEL_ROOT})
target_link_libraries(easel_classify PUBLIC easel_data easel_tf Threads::Threads)
easel_warnings(easel_classify)
