add_library(diffloc_bench STATIC
  cli.cpp
  command_mesh_info.cpp
  command_paths.cpp
  command_simulate.cpp
  command_wedges.cpp
  command_localize.cpp
  command_score.cpp
  command_bench.cpp
  command_run.cpp
  command_sweep.cpp
  command_doa.cpp
  command_odas_config.cpp
  command_render.cpp
  figures.cpp
  array_spec.cpp
  arrival_classification.cpp
  experiment.cpp
  parallel.cpp
  statistics.cpp
  suite.cpp
  sweep.cpp
  scoring.cpp
  mesh_source.cpp
)
add_library(diffloc::bench ALIAS diffloc_bench)
find_package(Threads REQUIRED)
target_link_libraries(diffloc_bench
  PUBLIC diffloc::core diffloc::sim diffloc::scenarios diffloc::render Threads::Threads
  PRIVATE CLI11::CLI11 yaml-cpp diffloc::warnings)

add_executable(diffloc main.cpp)
target_link_libraries(diffloc PRIVATE diffloc::bench diffloc::warnings)

if(DIFFLOC_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(diffloc_microbench micro/geometry_benchmark.cpp micro/sim_benchmark.cpp
                 micro/localizer_benchmark.cpp)
  target_link_libraries(diffloc_microbench PRIVATE diffloc::bench diffloc::core diffloc::sim diffloc::scenarios
                        benchmark::benchmark benchmark::benchmark_main diffloc::warnings)
  target_compile_definitions(diffloc_microbench PRIVATE
    DIFFLOC_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
endif()
