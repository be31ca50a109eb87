add_library(diffloc_scenarios STATIC
  room_builder.cpp
)
add_library(diffloc::scenarios ALIAS diffloc_scenarios)
target_link_libraries(diffloc_scenarios PUBLIC diffloc::core PRIVATE diffloc::warnings)
