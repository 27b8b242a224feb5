easel_add_test(NAME easel_cli_tests
  SOURCES cli_test.cpp cli_channels_test.cpp cli_abuffer_test.cpp cli_tf_editor_test.cpp
          cli_clipping_test.cpp
    cli_scene_panel_test.cpp cli_feature_controls_test.cpp
    cli_viewer_clipping_test.cpp
  LIBS easel_data nlohmann_json::nlohmann_json
  LABELS gpu)
target_compile_definitions(easel_cli_tests PRIVATE EASEL_EXE="$<TARGET_FILE:easel>")
add_dependencies(easel_cli_tests easel)

# The viewer's GL-free parts: standard views, the progressive quality ladder, scripted input,
# the camera interaction, the transfer-function editor's model, the file browser's model.
easel_add_test(NAME easel_viewer_tests SOURCES viewer_test.cpp tf_editor_test.cpp scene_edits_test.cpp tf_editor_2d_test.cpp file_browser_test.cpp crop_gizmo_test.cpp
  derived_data_task_test.cpp LIBS easel_viewer LABELS unit)

# The DICOM series picker's model, on series written at test time (vtk-dicom's writer), and the
# viewer opening one of two series of a folder (under xvfb-run).
easel_add_test(NAME easel_series_picker_tests
  SOURCES series_scan_test.cpp ${EASEL_ROOT}/tests/data/dicom/synthetic_series.cpp
  LIBS easel_viewer ${VTK_LIBRARIES} VTK::DICOM
  LABELS unit)
easel_add_test(NAME easel_cli_series_tests
  SOURCES cli_series_test.cpp ${EASEL_ROOT}/tests/data/dicom/synthetic_series.cpp
  LIBS easel_data ${VTK_LIBRARIES} VTK::DICOM
  LABELS gpu)
target_compile_definitions(easel_cli_series_tests PRIVATE EASEL_EXE="$<TARGET_FILE:easel>")
add_dependencies(easel_cli_series_tests easel)
