# libFuzzer targets (EASEL_FUZZ, the "sanitize" preset): one per parser Easel owns, each linking
# the real parser. scripts/fuzz.sh runs them for a bounded time with -print_final_stats; the
# fuzz_regress_* tests replay the committed seeds and every crash ever found (tests/fuzz/seeds).
set(EASEL_FUZZ_TARGETS scene transfer_function tf_import spatial_rule volume_headers
    volume_file mesh_file dicom_directory trx_file)
set(fuzz_libs_scene easel_data easel_tf)
set(fuzz_libs_transfer_function easel_tf)
set(fuzz_libs_tf_import easel_tf)
set(fuzz_libs_spatial_rule easel_tf)
set(fuzz_libs_volume_headers easel_data)
set(fuzz_libs_volume_file easel_data)
set(fuzz_libs_mesh_file easel_data)
set(fuzz_libs_dicom_directory easel_data)
set(fuzz_libs_trx_file easel_data)

add_custom_target(easel_fuzz_all)
foreach(t IN LISTS EASEL_FUZZ_TARGETS)
  add_executable(easel_fuzz_${t} fuzz_${t}.cpp)
  target_include_directories(easel_fuzz_${t} PRIVATE ${EASEL_ROOT})
  target_link_libraries(easel_fuzz_${t} PRIVATE ${fuzz_libs_${t}})
  target_link_options(easel_fuzz_${t} PRIVATE -fsanitize=fuzzer)
  easel_warnings(easel_fuzz_${t})
  add_dependencies(easel_fuzz_all easel_fuzz_${t})
  # The seeds and every crash found so far, replayed as a regression test (no fuzzing).
  add_test(NAME fuzz_regress_${t}
    COMMAND easel_fuzz_${t} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${t})
  set_tests_properties(fuzz_regress_${t} PROPERTIES LABELS "unit" TIMEOUT 300)
endforeach()
