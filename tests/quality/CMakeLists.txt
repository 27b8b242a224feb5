easel_add_test(NAME easel_quality_tests
  SOURCES ${CMAKE_SOURCE_DIR}/tests/raycast/gpu_fixture.cpp quality_ladder_test.cpp
  LIBS easel_renderer
  LABELS gpu)

# The plot script against a ladder CSV (matplotlib from Debian's python).
add_test(NAME quality_plot_script
  COMMAND ${EASEL_SYSTEM_PYTHON} ${CMAKE_SOURCE_DIR}/tests/quality/test_quality_plot.py
          ${CMAKE_SOURCE_DIR}/scripts/quality_plot.py ${CMAKE_BINARY_DIR}/test-output)
set_tests_properties(quality_plot_script PROPERTIES LABELS "unit" TIMEOUT 120)
