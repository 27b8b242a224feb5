# easel_warnings(target): the project's warning set; errors in CI (EASEL_WERROR).
function(easel_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wnon-virtual-dtor
    -Wno-missing-field-initializers)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wshadow=local)
  else()
    target_compile_options(${target} PRIVATE -Wshadow-uncaptured-local)
  endif()
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    # GCC 12 reports -Wrestrict inside libstdc++'s std::string operator+ at -O2 (GCC bug
    # 105651, a false positive): with -Werror it would fail any optimised build.
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(EASEL_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
