# The fused multi-volume benchmark: BSP raycaster, brute force, image-level and VTK multi-volume.
add_executable(easel_bench_fusion ${CMAKE_CURRENT_LIST_DIR}/fusion_bench.cpp
  ${CMAKE_CURRENT_LIST_DIR}/peer_vtk.cpp)
target_link_libraries(easel_bench_fusion PRIVATE easel_fusion easel_test_support CLI11::CLI11
  nlohmann_json::nlohmann_json)
easel_warnings(easel_bench_fusion)
add_test(NAME bench_smoke_fusion
  COMMAND easel_bench_fusion --smoke --cases phantoms --work-dir ${CMAKE_BINARY_DIR}/bench-smoke)
set_tests_properties(bench_smoke_fusion PROPERTIES LABELS "bench-smoke" TIMEOUT 300
  ENVIRONMENT "LP_NUM_THREADS=2")
