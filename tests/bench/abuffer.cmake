# The A-buffer benchmark: static-64, ppAO, ppDP and ppAO+ppDP frame times along an orbit on the
# tracts, molecule and decreasing scenes, the DCH, drops and errors against the CPU reference,
# and VTK 9.1's dual depth peeling (tests/peers/vtk_depth_peeling.py) in the same run.
add_executable(easel_bench_abuffer ${CMAKE_CURRENT_LIST_DIR}/abuffer_bench.cpp
  ${CMAKE_CURRENT_LIST_DIR}/peer_vtk.cpp)
target_link_libraries(easel_bench_abuffer PRIVATE easel_abuffer easel_data easel_test_support
  CLI11::CLI11 nlohmann_json::nlohmann_json)
easel_warnings(easel_bench_abuffer)
add_test(NAME bench_smoke_abuffer
  COMMAND easel_bench_abuffer --smoke --work-dir ${CMAKE_BINARY_DIR}/bench-smoke/abuffer)
set_tests_properties(bench_smoke_abuffer PROPERTIES LABELS "bench-smoke" TIMEOUT 300
  ENVIRONMENT "LP_NUM_THREADS=2")
