# easel_viewer: the interactive window and what it needs beyond the renderers: progressive
# quality, scripted input and the camera interaction (GL-free), loading off the render thread,
# recent files, the transfer-function editor (its model GL-free), the Dear ImGui panel.
add_library(easel_viewer progressive_quality.cpp event_script.cpp interaction.cpp
            scene_loader.cpp recent_files.cpp tf_editor.cpp viewer_panel.cpp abuffer_panel.cpp
            tf_editor_panel.cpp viewer_window.cpp)
target_include_directories(easel_viewer PUBLIC ${EASEL_ROOT})
target_link_libraries(easel_viewer PUBLIC easel_abuffer easel_fusion easel_renderer easel_data
  PRIVATE PkgConfig::IMGUI nlohmann_json::nlohmann_json)
easel_warnings(easel_viewer)
