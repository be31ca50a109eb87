add_library(diffloc_sim STATIC
  materials.cpp
  planar_polygons.cpp
  propagation_paths.cpp
  geometric_front_end.cpp
  odas_writer.cpp
  paths_json.cpp
  source_signal.cpp
  track.cpp
  wav_source.cpp
  utd.cpp
)
add_library(diffloc::sim ALIAS diffloc_sim)
target_link_libraries(diffloc_sim PUBLIC diffloc::core PRIVATE PkgConfig::SNDFILE diffloc::warnings)
