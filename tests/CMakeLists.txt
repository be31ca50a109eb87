include(GoogleTest)

add_executable(diffloc_tests
  bench/cli/array_spec_test.cpp
  bench/cli/cli_test.cpp
  bench/cli/doa_command_test.cpp
  bench/cli/live_command_test.cpp
  bench/cli/localize_command_test.cpp
  bench/cli/mesh_source_test.cpp
  bench/cli/render_command_test.cpp
  bench/cli/run_command_test.cpp
  bench/cli/keys_command_test.cpp
  bench/cli/score_command_test.cpp
  bench/eval/arrival_classification_test.cpp
  bench/eval/experiment_test.cpp
  bench/eval/figures_test.cpp
  bench/eval/paper_numbers_test.cpp
  bench/eval/readme_table_test.cpp
  bench/eval/parallel_test.cpp
  bench/eval/run_metrics_test.cpp
  bench/eval/scoring_test.cpp
  core/statistics_test.cpp
  core/float_median_test.cpp
  core/edge_points_test.cpp
  bench/eval/sweep_test.cpp
  core/atomic_file_test.cpp
  core/backward_tracer_test.cpp
  core/check_test.cpp
  core/csv_test.cpp
  core/odas_stream_test.cpp
  core/ospa_test.cpp
  core/source_tracks_test.cpp
  core/free_space_test.cpp
  scenarios/localizer_preset_test.cpp
  scenarios/scenario_grid_test.cpp
  core/localizer_test.cpp
  core/mesh_export_test.cpp
  core/mesh_loader_test.cpp
  core/mesh_test.cpp
  core/mesh_topology_test.cpp
  core/normal_orientation_test.cpp
  core/odas_reader_test.cpp
  core/option_check_test.cpp
  core/particle_filter_test.cpp
  core/random_vec3_test.cpp
  core/ray_caster_test.cpp
  core/seed_test.cpp
  core/string_format_test.cpp
  core/text_file_test.cpp
  core/trajectory_test.cpp
  core/tum_stream_test.cpp
  core/wedge_index_test.cpp
  core/wedge_json_test.cpp
  core/wedge_test.cpp
  core/forward_scoring_test.cpp
  core/bands_test.cpp
  core/materials_test.cpp
  core/planar_polygons_test.cpp
  core/propagation_paths_test.cpp
  core/utd_test.cpp
  integration/accuracy_gate_test.cpp
  integration/shared_data_test.cpp
  integration/user_mesh_test.cpp
  render/canvas_test.cpp
  render/image_test.cpp
  render/plot_test.cpp
  render/scene_test.cpp
  render/text_test.cpp
  scenarios/localizer_params_test.cpp
  scenarios/room_builder_test.cpp
  scenarios/scenario_keys_test.cpp
  scenarios/scenario_test.cpp
  scenarios/scenario_yaml_test.cpp
  scenarios/simulation_test.cpp
  scenarios/yaml_reader_test.cpp
  sim/array_recording_test.cpp
  sim/array_signal_test.cpp
  sim/band_spectrum_test.cpp
  sim/fft_test.cpp
  sim/front_end_common_test.cpp
  sim/short_time_energy_test.cpp
  sim/gcc_phat_test.cpp
  sim/hop_stream_test.cpp
  sim/geometric_front_end_test.cpp
  sim/impulse_response_test.cpp
  sim/mic_array_test.cpp
  sim/odas_writer_test.cpp
  sim/onset_front_end_test.cpp
  sim/beam_arrival_timer_test.cpp
  sim/paths_json_test.cpp
  sim/room_acoustics_test.cpp
  sim/source_signal_test.cpp
  sim/source_waveform_test.cpp
  sim/sphere_grid_test.cpp
  sim/srp_phat_test.cpp
  sim/track_test.cpp
  sim/wav_source_test.cpp
  sim/wav_writer_test.cpp
)
target_link_libraries(diffloc_tests PRIVATE diffloc::bench diffloc::render diffloc::core diffloc::scenarios diffloc::sim
                      GTest::gtest_main PkgConfig::SNDFILE diffloc::warnings)
# Test helpers are included as "tests/…" from the project root.
target_include_directories(diffloc_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(diffloc_tests PRIVATE
  DIFFLOC_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data"
  DIFFLOC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  DIFFLOC_BINARY="$<TARGET_FILE:diffloc>")
add_dependencies(diffloc_tests diffloc)
# The accuracy gates run whole scenarios over seeds, and the interrupted sweep renders audio in a
# child process: label them "slow" so that they can be run apart (ctest -L slow) or left out
# (ctest -LE slow, as the sanitizer pass does).
set(slow_tests "AccuracyGate.*:Sweep.SigtermLeavesWholeFilesAndTheRerunResumes")
gtest_discover_tests(diffloc_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "${slow_tests}"
                     PROPERTIES LABELS slow)
gtest_discover_tests(diffloc_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "-${slow_tests}")
