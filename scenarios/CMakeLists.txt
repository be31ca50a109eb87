# Built-in scenes (builtin/*.yaml), their grid (grid/*.yaml) and presets (presets/*.yaml),
# embedded as text.
function(diffloc_embed_yaml dir function out)
  file(GLOB yaml CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.yaml")
  add_custom_command(
    OUTPUT "${out}"
    COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/${dir} -DFUNCTION=${function}
            -DOUT=${out} -P ${PROJECT_SOURCE_DIR}/cmake/embed_yaml.cmake
    DEPENDS ${yaml} ${PROJECT_SOURCE_DIR}/cmake/embed_yaml.cmake
    COMMENT "Embedding ${dir}/*.yaml")
endfunction()
set(builtin_cpp "${CMAKE_CURRENT_BINARY_DIR}/builtin_scenarios.cpp")
set(presets_cpp "${CMAKE_CURRENT_BINARY_DIR}/builtin_presets.cpp")
diffloc_embed_yaml(builtin BuiltinScenarioFiles "${builtin_cpp}")
diffloc_embed_yaml(presets BuiltinPresetFiles "${presets_cpp}")
set(grid_cpp "${CMAKE_CURRENT_BINARY_DIR}/builtin_grid.cpp")
diffloc_embed_yaml(grid BuiltinGridFiles "${grid_cpp}")

add_library(diffloc_scenarios STATIC
  localizer_params.cpp
  localizer_preset.cpp
  room_builder.cpp
  scenario.cpp
  scenario_grid.cpp
  scenario_keys.cpp
  scenario_yaml.cpp
  scenario_yaml_write.cpp
  recording_front_end.cpp
  simulation.cpp
  yaml_reader.cpp
  "${builtin_cpp}"
  "${presets_cpp}"
  "${grid_cpp}"
)
add_library(diffloc::scenarios ALIAS diffloc_scenarios)
target_link_libraries(diffloc_scenarios PUBLIC diffloc::core diffloc::sim PRIVATE yaml-cpp diffloc::warnings)
