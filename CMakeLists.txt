cmake_minimum_required(VERSION 3.25)
project(Easel VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(EASEL_WERROR "Treat warnings as errors (CI)" OFF)
option(EASEL_BUILD_TESTS "Build tests" ON)
option(EASEL_BUILD_BENCH "Build benchmarks" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
include(EaselDependencies)
include(EaselWarnings)
include(EaselSanitizers)

# Every library includes from the repository root: #include "data/volume.h".
set(EASEL_ROOT ${CMAKE_SOURCE_DIR})

add_subdirectory(data)
add_subdirectory(tf)
add_subdirectory(classify)
add_subdirectory(classify/registration)
add_subdirectory(renderer)
add_subdirectory(fusion)
add_subdirectory(app/viewer)
add_subdirectory(app)

if(EASEL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
