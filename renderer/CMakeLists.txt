# easel_renderer: GL contexts, RAII GL objects, shader assembly and cache, the GPU raycaster.
# easel_reference (renderer/reference): the CPU reference raycaster, GL-free.
add_subdirectory(reference)
include(${CMAKE_CURRENT_SOURCE_DIR}/gl/gl.cmake)        # contexts, loader, objects
include(${CMAKE_CURRENT_SOURCE_DIR}/shader/shader.cmake) # assembler, compile
include(${CMAKE_CURRENT_SOURCE_DIR}/raycast/raycast.cmake) # the GPU raycaster
target_sources(easel_renderer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/frame_setup.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/quality/quality_ladder.cpp)  # the speed/accuracy ladder
