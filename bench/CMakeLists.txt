# cli/: the `diffloc` command line (one file per subcommand); eval/: the evaluation
# (experiments, scoring, arrival classification, suite, sweeps, figures);
# micro/: Google Benchmark.
add_library(diffloc_bench STATIC
  cli/cli.cpp
  cli/command_mesh_info.cpp
  cli/command_paths.cpp
  cli/command_simulate.cpp
  cli/command_wedges.cpp
  cli/command_localize.cpp
  cli/command_score.cpp
  cli/command_bench.cpp
  cli/command_run.cpp
  cli/command_sweep.cpp
  cli/command_doa.cpp
  cli/command_odas_config.cpp
  cli/command_render.cpp
  cli/command_keys.cpp
  cli/array_spec.cpp
  cli/localize_answer.cpp
  cli/localizer_inputs.cpp
  cli/command_live.cpp
  cli/byte_stream.cpp
  cli/doa_stream.cpp
  cli/mesh_source.cpp
  eval/error_time_figure.cpp
  eval/figures.cpp
  eval/arrival_classification.cpp
  eval/experiment.cpp
  eval/parallel.cpp
  eval/suite.cpp
  eval/sweep.cpp
  eval/paper_numbers.cpp
  eval/run_metrics.cpp
  eval/suite_files.cpp
  eval/suite_tables.cpp
  eval/scoring.cpp
  eval/seed_runner.cpp
)
add_library(diffloc::bench ALIAS diffloc_bench)
find_package(Threads REQUIRED)
target_link_libraries(diffloc_bench
  PUBLIC diffloc::core diffloc::sim diffloc::scenarios diffloc::render Threads::Threads
  PRIVATE CLI11::CLI11 yaml-cpp diffloc::warnings)

add_executable(diffloc cli/main.cpp)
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
