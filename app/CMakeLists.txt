# easel: the command-line front end (render, info, view). Thin: no algorithms here.
add_executable(easel main.cpp options.cpp condition_options.cpp render_command.cpp
  info_command.cpp info_json.cpp view_command.cpp quality_command.cpp vessel_options.cpp
  vessel_commands.cpp register_command.cpp)
target_link_libraries(easel PRIVATE easel_viewer easel_abuffer easel_fusion easel_renderer easel_data easel_tf CLI11::CLI11
  nlohmann_json::nlohmann_json)
easel_warnings(easel)
