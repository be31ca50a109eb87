include(GoogleTest)

add_executable(diffloc_tests
  cli_test.cpp
  mesh_test.cpp
  normal_orientation_test.cpp
  ray_caster_test.cpp
  room_builder_test.cpp
  shared_data_test.cpp
  utd_test.cpp
  propagation_paths_test.cpp
  scenario_test.cpp
  scenario_yaml_test.cpp
  front_end_test.cpp
  backward_tracer_test.cpp
  localizer_test.cpp
  readers_test.cpp
  accuracy_gate_test.cpp
  arrival_classification_test.cpp
  signal_front_end_test.cpp
  signal_scenario_test.cpp
  wav_source_test.cpp
  wedge_test.cpp
  sweep_test.cpp
  seed_test.cpp
  user_mesh_test.cpp
  onset_front_end_test.cpp
  delay_test.cpp
  render_test.cpp
)
target_link_libraries(diffloc_tests PRIVATE diffloc::bench diffloc::render diffloc::core diffloc::scenarios diffloc::sim
                      GTest::gtest_main PkgConfig::SNDFILE diffloc::warnings)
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
