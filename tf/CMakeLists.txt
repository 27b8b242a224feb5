# easel_tf: transfer functions, their tables and presets (GL-free).
add_library(easel_tf transfer_function.cpp)
target_include_directories(easel_tf PUBLIC ${EASEL_ROOT})
target_link_libraries(easel_tf PUBLIC easel_data glm::glm)
easel_warnings(easel_tf)
