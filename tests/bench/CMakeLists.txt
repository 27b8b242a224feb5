# Benchmarks: full runs through scripts/bench.sh; CI runs each once at tiny size (bench-smoke).
add_executable(easel_bench_raycast raycast_bench.cpp peer_vtk.cpp)
# easel_test_support: the same data root, source root and CI rule as the tests.
target_link_libraries(easel_bench_raycast PRIVATE easel_renderer easel_data easel_tf
  easel_test_support CLI11::CLI11 nlohmann_json::nlohmann_json)
easel_warnings(easel_bench_raycast)

add_test(NAME bench_smoke_raycast
  COMMAND easel_bench_raycast --smoke --cases phantom,bonsai
          --work-dir ${CMAKE_BINARY_DIR}/bench-smoke)
set_tests_properties(bench_smoke_raycast PROPERTIES LABELS "bench-smoke" TIMEOUT 300
  ENVIRONMENT "LP_NUM_THREADS=2")

include(${CMAKE_CURRENT_SOURCE_DIR}/fusion.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/abuffer.cmake)

add_executable(easel_bench_tf tf_bench.cpp)
target_link_libraries(easel_bench_tf PRIVATE easel_renderer easel_data easel_tf
  CLI11::CLI11 nlohmann_json::nlohmann_json)
easel_warnings(easel_bench_tf)
add_test(NAME bench_smoke_tf COMMAND easel_bench_tf --smoke)
set_tests_properties(bench_smoke_tf PROPERTIES LABELS "bench-smoke" TIMEOUT 300
  ENVIRONMENT "LP_NUM_THREADS=2")

# BSP of the fused volumes' boxes: build time and size for 2-16 boxes (GL-free).
add_executable(easel_bench_bsp bsp_bench.cpp)
target_link_libraries(easel_bench_bsp PRIVATE easel_fusion_bsp CLI11::CLI11
  nlohmann_json::nlohmann_json)
easel_warnings(easel_bench_bsp)
add_test(NAME bench_smoke_bsp COMMAND easel_bench_bsp --smoke)
set_tests_properties(bench_smoke_bsp PROPERTIES LABELS "bench-smoke" TIMEOUT 300)

# Neighbourhood meta-data (time, memory, SciPy's box filter side by side) and the frame cost of
# 0-4 spatial rules.
add_executable(easel_bench_nmd nmd_bench.cpp)
target_link_libraries(easel_bench_nmd PRIVATE easel_renderer easel_classify easel_data easel_tf
  easel_test_support CLI11::CLI11 nlohmann_json::nlohmann_json)
easel_warnings(easel_bench_nmd)
add_test(NAME bench_smoke_nmd
  COMMAND easel_bench_nmd --smoke --work-dir ${CMAKE_BINARY_DIR}/bench-smoke)
set_tests_properties(bench_smoke_nmd PROPERTIES LABELS "bench-smoke" TIMEOUT 300
  ENVIRONMENT "LP_NUM_THREADS=2")

# Boundary-aware reconstruction against post-classified trilinear at equal step, 1/2/4 features:
# frame time beside the false-shell opacity, the image error against the truth and preprocessing.
add_executable(easel_bench_boundary boundary_bench.cpp)
target_link_libraries(easel_bench_boundary PRIVATE easel_renderer easel_classify easel_data
  easel_tf CLI11::CLI11 nlohmann_json::nlohmann_json)
easel_warnings(easel_bench_boundary)
add_test(NAME bench_smoke_boundary COMMAND easel_bench_boundary --smoke)
set_tests_properties(bench_smoke_boundary PROPERTIES LABELS "bench-smoke" TIMEOUT 300
  ENVIRONMENT "LP_NUM_THREADS=2")

# Sato vesselness, 3 and 5 scales, 1 thread and all, beside scikit-image's sato in the same run
# (tests/peers/skimage_sato.py) on the CTA crop and a 256^3 volume (GL-free).
add_executable(easel_bench_vesselness vesselness_bench.cpp)
target_link_libraries(easel_bench_vesselness PRIVATE easel_classify easel_data easel_test_support
  CLI11::CLI11 nlohmann_json::nlohmann_json)
easel_warnings(easel_bench_vesselness)
add_test(NAME bench_smoke_vesselness
  COMMAND easel_bench_vesselness --smoke --work-dir ${CMAKE_BINARY_DIR}/bench-smoke/vesselness)
set_tests_properties(bench_smoke_vesselness PROPERTIES LABELS "bench-smoke" TIMEOUT 300)

# Vessel-shift tuning: exhaustive and coarse-to-fine searches at downsample 1-3 on the vessel
# phantom and the CTA crop (time per stage, field difference from the full search), and the
# frame cost of the shift lookup against the plain function (GPU and CPU reference).
add_executable(easel_bench_vessel_shift vessel_shift_bench.cpp)
target_link_libraries(easel_bench_vessel_shift PRIVATE easel_renderer easel_classify easel_data
  easel_tf easel_test_support CLI11::CLI11 nlohmann_json::nlohmann_json)
easel_warnings(easel_bench_vessel_shift)
add_test(NAME bench_smoke_vessel_shift COMMAND easel_bench_vessel_shift --smoke)
set_tests_properties(bench_smoke_vessel_shift PROPERTIES LABELS "bench-smoke" TIMEOUT 300
  ENVIRONMENT "LP_NUM_THREADS=2")

# Two-channel volumes (dual-energy phantom, stroke T2/FLAIR): the second channel's frame cost
# against one channel and against a 2D function over gradient magnitude, packed against separate
# textures, table against analytic.
add_executable(easel_bench_channels channels_bench.cpp)
target_link_libraries(easel_bench_channels PRIVATE easel_renderer easel_data easel_tf
  easel_test_support CLI11::CLI11 nlohmann_json::nlohmann_json)
easel_warnings(easel_bench_channels)
add_test(NAME bench_smoke_channels COMMAND easel_bench_channels --smoke)
set_tests_properties(bench_smoke_channels PROPERTIES LABELS "bench-smoke" TIMEOUT 300
  ENVIRONMENT "LP_NUM_THREADS=2")

# Atlas registration (registerImages): time, peak memory (forked child per case) and error
# against a known warp, Demons and Morphons, a synthetic 128^3 head and the ICBM 2009 template.
add_executable(easel_bench_registration registration_bench.cpp)
target_link_libraries(easel_bench_registration PRIVATE easel_registration easel_data
  easel_test_support CLI11::CLI11 nlohmann_json::nlohmann_json)
easel_warnings(easel_bench_registration)
add_test(NAME bench_smoke_registration COMMAND easel_bench_registration --smoke)
set_tests_properties(bench_smoke_registration PROPERTIES LABELS "bench-smoke" TIMEOUT 300)

# Regions of interest: the frame cost of distance-based de-emphasis, GPU and reference.
add_executable(easel_bench_roi roi_bench.cpp)
target_link_libraries(easel_bench_roi PRIVATE easel_renderer easel_data easel_tf CLI11::CLI11
  nlohmann_json::nlohmann_json)
easel_warnings(easel_bench_roi)
add_test(NAME bench_smoke_roi COMMAND easel_bench_roi --smoke)
set_tests_properties(bench_smoke_roi PROPERTIES LABELS "bench-smoke" TIMEOUT 300
  ENVIRONMENT "LP_NUM_THREADS=2")

# Exact distance transform against VTK's vtkImageEuclideanDistance (tests/peers/vtk_distance.py).
add_executable(easel_bench_distance distance_bench.cpp)
target_link_libraries(easel_bench_distance PRIVATE easel_classify easel_data easel_test_support
  CLI11::CLI11 nlohmann_json::nlohmann_json)
easel_warnings(easel_bench_distance)
add_test(NAME bench_smoke_distance COMMAND easel_bench_distance --smoke)
set_tests_properties(bench_smoke_distance PROPERTIES LABELS "bench-smoke" TIMEOUT 300)
