# Benchmarks: full runs through scripts/bench.sh; CI runs each once at tiny size (bench-smoke).
add_executable(easel_bench_raycast raycast_bench.cpp peer_vtk.cpp)
target_link_libraries(easel_bench_raycast PRIVATE easel_renderer easel_data easel_tf CLI11::CLI11
  nlohmann_json::nlohmann_json)
target_compile_definitions(easel_bench_raycast PRIVATE
  EASEL_SOURCE_DIR="${CMAKE_SOURCE_DIR}" EASEL_DATA_DIR_DEFAULT="${EASEL_DATA_DIR_DEFAULT}")
target_include_directories(easel_bench_raycast PRIVATE ${EASEL_ROOT})
easel_warnings(easel_bench_raycast)

add_test(NAME bench_smoke_raycast
  COMMAND easel_bench_raycast --smoke --cases phantom,bonsai
          --work-dir ${CMAKE_BINARY_DIR}/bench-smoke)
set_tests_properties(bench_smoke_raycast PROPERTIES LABELS "bench-smoke" TIMEOUT 300
  ENVIRONMENT "LP_NUM_THREADS=2")
