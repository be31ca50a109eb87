file(GLOB builtin_yaml CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/builtin/*.yaml")
set(builtin_cpp "${CMAKE_CURRENT_BINARY_DIR}/builtin_scenarios.cpp")
add_custom_command(
  OUTPUT "${builtin_cpp}"
  COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/builtin -DOUT=${builtin_cpp}
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_scenarios.cmake
  DEPENDS ${builtin_yaml} ${PROJECT_SOURCE_DIR}/cmake/embed_scenarios.cmake
  COMMENT "Embedding built-in scenarios")

add_library(diffloc_scenarios STATIC
  localizer_params.cpp
  room_builder.cpp
  scenario.cpp
  scenario_keys.cpp
  scenario_yaml.cpp
  scenario_yaml_write.cpp
  recording_front_end.cpp
  simulation.cpp
  yaml_reader.cpp
  "${builtin_cpp}"
)
add_library(diffloc::scenarios ALIAS diffloc_scenarios)
target_link_libraries(diffloc_scenarios PUBLIC diffloc::core diffloc::sim PRIVATE yaml-cpp diffloc::warnings)
