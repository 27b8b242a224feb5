# data/phantom sources (part of easel_data): procedural phantoms with analytic ground truth.
target_sources(easel_data PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/random.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/phantom.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/torso_phantom.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/vessel_phantom.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/partial_volume_phantom.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/air_pocket_phantom.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sinus_phantom.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/dual_energy_phantom.cpp
)
