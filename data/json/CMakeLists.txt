# data/json sources (part of easel_data): JSON documents with line numbers and typed field
# access shared by the scene and transfer-function formats.
target_sources(easel_data PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/json_locator.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/json_document.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/json_fields.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/json_file_write.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/json_print.cpp
)
# Formats in other libraries (easel_tf) parse through json_fields.h, so the dependency is public.
target_link_libraries(easel_data PUBLIC nlohmann_json::nlohmann_json)
