# tests/renderer: one easel_add_test per area (the raycaster adds its own below).

# The GLSL assembler, GL-free.
easel_add_test(NAME easel_shader_assembler_tests
  SOURCES shader_assembler_test.cpp
  LIBS easel_renderer
  LABELS unit)

# Contexts per backend, RAII objects and limits, shader compilation. The glfw cases need an X
# display: the ctest entry below runs them under xvfb-run, so discovery leaves them out (where
# xvfb-run is missing they stay in, and skip naming it).
find_program(EASEL_XVFB_RUN xvfb-run)
set(glfw_cases "GlBackend.Glfw:GlfwWindow.*")
set(discover "*")
if(EASEL_XVFB_RUN)
  set(discover "-${glfw_cases}")
endif()
easel_add_test(NAME easel_gl_tests
  SOURCES gl_context_test.cpp gl_objects_test.cpp gl_compile_test.cpp
  LIBS easel_renderer
  LABELS gpu
  DISCOVER_FILTER "${discover}")

if(EASEL_XVFB_RUN)
  add_test(NAME easel_gl_tests.glfw_under_xvfb
    COMMAND ${EASEL_XVFB_RUN} -a $<TARGET_FILE:easel_gl_tests> --gtest_filter=${glfw_cases})
  set_tests_properties(easel_gl_tests.glfw_under_xvfb PROPERTIES
    LABELS gpu
    ENVIRONMENT "LP_NUM_THREADS=2;EASEL_TEST_OUTPUT=${CMAKE_BINARY_DIR}/test-output"
    # A skip would pass silently: under xvfb-run nothing may skip.
    FAIL_REGULAR_EXPRESSION "SKIPPED")
endif()
