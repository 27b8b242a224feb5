easel_add_test(NAME easel_cli_tests
  SOURCES cli_test.cpp cli_channels_test.cpp cli_abuffer_test.cpp cli_tf_editor_test.cpp
  LIBS easel_data nlohmann_json::nlohmann_json
  LABELS gpu)
target_compile_definitions(easel_cli_tests PRIVATE EASEL_EXE="$<TARGET_FILE:easel>")
add_dependencies(easel_cli_tests easel)

# The viewer's GL-free parts: standard views, the progressive quality ladder, scripted input,
# the camera interaction, the transfer-function editor's model.
easel_add_test(NAME easel_viewer_tests SOURCES viewer_test.cpp tf_editor_test.cpp LIBS easel_viewer LABELS unit)
