add_library(diffloc_core STATIC
  atomic_file.cpp
  string_format.cpp
  text_file.cpp
  csv.cpp
  mesh.cpp
  mesh_export.cpp
  mesh_loader.cpp
  mesh_topology.cpp
  normal_orientation.cpp
  localizer.cpp
  free_space.cpp
  particle_filter.cpp
  source_tracks.cpp
  particle_weights.cpp
  backward_tracer.cpp
  wedge_index.cpp
  odas_reader.cpp
  odas_stream.cpp
  ospa.cpp
  trajectory.cpp
  tum_stream.cpp
  ray_caster.cpp
  wedge.cpp
  wedge_chains.cpp
  wedge_geometry.cpp
  edge_points.cpp
  wedge_json.cpp
  materials.cpp
  planar_polygons.cpp
  path_candidates.cpp
  path_search.cpp
  propagation_paths.cpp
  utd.cpp
  forward_scoring.cpp
  statistics.cpp
  float_median.cpp
)
add_library(diffloc::core ALIAS diffloc_core)
target_include_directories(diffloc_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(diffloc_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE embree assimp::assimp diffloc::warnings)

# The particle weights loop (particle_weights.cpp) is vectorised across particles; comparisons
# on doubles may only be turned into vector min/max when floating-point exceptions are not
# observed (diffloc never reads them).
set_source_files_properties(particle_weights.cpp PROPERTIES COMPILE_OPTIONS "-fno-trapping-math")
