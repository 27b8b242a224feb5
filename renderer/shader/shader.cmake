# renderer/shader: the pure GLSL assembler (GL-free) and program compilation.
target_sources(easel_renderer PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/assembler.cpp
  ${CMAKE_CURRENT_LIST_DIR}/compile.cpp
)
# Built-in shader root; EASEL_SHADER_DIR overrides it at run time (installed binaries).
set_source_files_properties(${CMAKE_CURRENT_LIST_DIR}/assembler.cpp PROPERTIES
  COMPILE_DEFINITIONS "EASEL_SHADER_DIR_DEFAULT=\"${CMAKE_SOURCE_DIR}/shaders\"")
