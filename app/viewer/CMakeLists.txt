# easel_viewer: the interactive window and what it needs beyond the renderers: progressive
# quality, scripted input and the camera interaction (GL-free), loading off the render thread,
# recent files, the transfer-function editor (its model GL-free), the Dear ImGui panel, the
# file browser and DICOM series picker (their models GL-free).
add_library(easel_viewer progressive_quality.cpp event_script.cpp interaction.cpp
            scene_loader.cpp recent_files.cpp tf_editor_base.cpp tf_editor.cpp tf_editor_2d.cpp
            viewer_panel.cpp abuffer_panel.cpp
            tf_editor_panel.cpp tf_canvas_2d.cpp tf_density.cpp tf_convert.cpp shown_scene.cpp script_player.cpp scene_edits.cpp scene_panel.cpp condition_text.cpp feature_panel.cpp
            clip_panel.cpp pointer_input.cpp derived_data_task.cpp viewer_window.cpp
            file_browser.cpp save_target.cpp series_scan.cpp file_dialog.cpp dicom_access.cpp
            crop_gizmo.cpp)
target_include_directories(easel_viewer PUBLIC ${EASEL_ROOT})
target_link_libraries(easel_viewer PUBLIC easel_abuffer easel_fusion easel_renderer easel_data
  PRIVATE PkgConfig::IMGUI nlohmann_json::nlohmann_json)
easel_warnings(easel_viewer)
