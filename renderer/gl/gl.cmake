# renderer/gl: the GL loader (easel_glad, generated), contexts and RAII objects (easel_renderer).

# glad2 from Debian's python3-glad, generated at build time and never committed. --reproducible
# makes it use its bundled Khronos specs (the build has no network). No libGL is linked: every
# backend loads the entry points through its own getProcAddress (see context.cpp).
set(EASEL_GLAD_DIR ${CMAKE_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${EASEL_GLAD_DIR}/src/gl.c ${EASEL_GLAD_DIR}/include/glad/gl.h
         ${EASEL_GLAD_DIR}/include/KHR/khrplatform.h
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${EASEL_GLAD_DIR}
  COMMAND ${EASEL_SYSTEM_PYTHON} -m glad --quiet --api gl:core=4.5 --out-path ${EASEL_GLAD_DIR}
          --reproducible c
  DEPENDS ${CMAKE_CURRENT_LIST_FILE}
  COMMENT "Generating the glad2 OpenGL 4.5 core loader"
  VERBATIM)
add_library(easel_glad STATIC ${EASEL_GLAD_DIR}/src/gl.c ${EASEL_GLAD_DIR}/include/glad/gl.h)
# SYSTEM: generated code is not held to the project's warning set.
target_include_directories(easel_glad SYSTEM PUBLIC ${EASEL_GLAD_DIR}/include)
set_target_properties(easel_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)

# easel_renderer: contexts, GL wrappers, shader assembly (shader.cmake) and, later, the raycaster.
add_library(easel_renderer STATIC
  ${CMAKE_CURRENT_LIST_DIR}/context.cpp
  ${CMAKE_CURRENT_LIST_DIR}/context_egl.cpp
  ${CMAKE_CURRENT_LIST_DIR}/context_osmesa.cpp
  ${CMAKE_CURRENT_LIST_DIR}/context_glfw.cpp
  ${CMAKE_CURRENT_LIST_DIR}/objects.cpp
)
target_include_directories(easel_renderer PUBLIC ${EASEL_ROOT})
target_link_libraries(easel_renderer
  # GLFW is public: the viewer drives the window returned by Context::window().
  PUBLIC easel_data easel_tf easel_registration easel_glad PkgConfig::GLFW
  PRIVATE PkgConfig::EGL PkgConfig::OSMESA)
easel_warnings(easel_renderer)
