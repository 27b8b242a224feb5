# Tests: GoogleTest under CTest. Labels: unit (no GL, no data), gpu (needs a GL 4.5 context,
# llvmpipe is enough), data (needs the studies under EASEL_DATA_DIR; may use GL too),
# bench-smoke.
include(GoogleTest)

set(EASEL_DATA_DIR_DEFAULT "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH
    "Root of the shared studies (overridable at run time by EASEL_DATA_DIR)")

add_library(easel_test_support STATIC support/data_root.cpp support/golden.cpp support/unprivileged.cpp
  support/mesh_checks.cpp)
target_include_directories(easel_test_support PUBLIC ${EASEL_ROOT})
target_compile_definitions(easel_test_support PRIVATE
  EASEL_DATA_DIR_DEFAULT="${EASEL_DATA_DIR_DEFAULT}"
  EASEL_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  EASEL_TEST_OUTPUT_DEFAULT="${CMAKE_BINARY_DIR}/test-output")
target_link_libraries(easel_test_support PUBLIC easel_data GTest::gtest PRIVATE PkgConfig::OIIO)
easel_warnings(easel_test_support)

# Every executable of label unit: what the sanitize stage of CI builds (scripts/sanitize-test.sh)
# instead of the whole tree.
add_custom_target(easel_unit_tests)

# easel_add_test(NAME <exe> SOURCES ... LIBS ... LABELS ... [DISCOVER_FILTER gtest-filter])
# DISCOVER_FILTER leaves cases out of discovery that another ctest entry runs (under xvfb-run).
# One executable per area; each GoogleTest case becomes a CTest test carrying the labels.
# llvmpipe is pinned to 2 threads so that timings and images are reproducible.
function(easel_add_test)
  cmake_parse_arguments(T "" "NAME;DISCOVER_FILTER" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE easel_test_support GTest::gtest_main ${T_LIBS})
  easel_warnings(${T_NAME})
  # gtest_discover_tests flattens PROPERTIES into one list, so each property gets exactly one
  # value here: one label per executable, one environment variable.
  list(LENGTH T_LABELS n)
  if(NOT n EQUAL 1)
    message(FATAL_ERROR "easel_add_test(${T_NAME}): give exactly one label, got '${T_LABELS}'")
  endif()
  if(T_LABELS STREQUAL "unit")
    add_dependencies(easel_unit_tests ${T_NAME})
  endif()
  if(EASEL_SANITIZE)
    # Under the sanitizers a process takes 0.65 s to start (VTK's libraries, ASan's shadow
    # memory): one ctest entry per executable, not per case, cut the unit suite from 570 s to
    # 116 s on 2 cores. gtest still names every failing case in the output.
    set(gtest_filter)
    if(T_DISCOVER_FILTER)
      set(gtest_filter "--gtest_filter=${T_DISCOVER_FILTER}")
    endif()
    add_test(NAME ${T_NAME} COMMAND ${T_NAME} ${gtest_filter})
    set_tests_properties(${T_NAME} PROPERTIES LABELS ${T_LABELS} ENVIRONMENT LP_NUM_THREADS=2)
    return()
  endif()
  set(filter)
  if(T_DISCOVER_FILTER)
    set(filter TEST_FILTER ${T_DISCOVER_FILTER})
  endif()
  gtest_discover_tests(${T_NAME}
    ${filter}
    DISCOVERY_MODE PRE_TEST
    PROPERTIES LABELS ${T_LABELS} ENVIRONMENT LP_NUM_THREADS=2
    DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(data)
add_subdirectory(tf)
add_subdirectory(classify)
add_subdirectory(registration)
add_subdirectory(reference)
add_subdirectory(raycast)
add_subdirectory(render)
add_subdirectory(renderer)
add_subdirectory(app)
add_subdirectory(extremes)
add_subdirectory(quality)
add_subdirectory(fusion)
add_subdirectory(abuffer)
if(EASEL_FUZZ)
  add_subdirectory(fuzz)
  add_dependencies(easel_unit_tests easel_fuzz_all)
endif()
if(EASEL_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# The VTK peer's own tests (spec validation and the VTK behaviours the benchmark relies on).
add_test(NAME vtk_peer_tests
  COMMAND xvfb-run -a ${EASEL_SYSTEM_PYTHON} ${CMAKE_SOURCE_DIR}/tests/peers/test_vtk_raycast.py)
set_tests_properties(vtk_peer_tests PROPERTIES LABELS "gpu" TIMEOUT 300
  ENVIRONMENT "LP_NUM_THREADS=2")
