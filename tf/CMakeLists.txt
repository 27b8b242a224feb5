# easel_tf: widgets, transfer functions, their tables, classifiers, files and presets (GL-free).
include(EmbedPresets)
file(GLOB EASEL_PRESET_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/presets/*.json)
easel_embed_presets(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/tf/preset_documents.h
                    FILES ${EASEL_PRESET_FILES})

add_library(easel_tf
  widget.cpp
  transfer_function.cpp
  classifiers.cpp
  spatial_conditions.cpp
  spatial_conditions_json.cpp
  condition_program.cpp
  condition_tables.cpp
  vessel_shift_tables.cpp
  labels.cpp
  tf_file.cpp
  presets.cpp
  preintegration.cpp
  spatial_rules.cpp
  import/paraview_colormap.cpp
  import/slicer_volume_property.cpp
)
target_include_directories(easel_tf PUBLIC ${EASEL_ROOT}
                           PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(easel_tf PUBLIC easel_data glm::glm)
easel_warnings(easel_tf)
