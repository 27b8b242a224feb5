# The sanitizer and fuzzing configuration (CMakePresets.json "sanitize", scripts/fuzz.sh):
#  - EASEL_SANITIZE: AddressSanitizer and UndefinedBehaviorSanitizer on everything Easel builds
#    (UB aborts rather than continuing, so a test cannot pass over it);
#  - EASEL_FUZZ: the libFuzzer targets of tests/fuzz (clang only). Easel's libraries get
#    libFuzzer's coverage instrumentation (fuzzer-no-link), which the ordinary test executables
#    link with too, so one configuration runs both the unit suite and the fuzzers.
option(EASEL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(EASEL_FUZZ "Build the libFuzzer targets in tests/fuzz (clang)" OFF)

if(EASEL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

if(EASEL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "EASEL_FUZZ needs clang (libFuzzer); configure with the 'sanitize' "
                        "preset or CMAKE_CXX_COMPILER=clang++-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
  add_link_options(-fsanitize=fuzzer-no-link)
endif()
