# easel_warnings(target): the project's warning set; errors in CI (EASEL_WERROR).
function(easel_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow=local
    -Wnon-virtual-dtor -Wno-missing-field-initializers)
  if(EASEL_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
