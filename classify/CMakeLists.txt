# easel_classify (GL-free): neighbourhood meta-data for spatial conditions, boundary-aware
# reconstruction, Sato vesselness and the vessel-shift tuning with its cache and metrics.
add_library(easel_classify nmd.cpp nmd_encoder.cpp nmd_cache.cpp condition_measure.cpp
            boundary_features.cpp boundary_aware.cpp
            vessel_shift.cpp vessel_shift_cache.cpp lattice_filters.cpp
            scalar_grid.cpp gaussian_kernels.cpp distance_transform.cpp hessian.cpp eigen3.cpp vesselness.cpp
            vessel_metrics.cpp material_separability.cpp)
target_include_directories(easel_classify PUBLIC ${EASEL_ROOT})
target_link_libraries(easel_classify PUBLIC easel_data easel_tf Threads::Threads)
easel_warnings(easel_classify)
