add_library(diffloc_sim STATIC
  array_signal.cpp
  band_spectrum.cpp
  fft.cpp
  impulse_response.cpp
  mic_array.cpp
  room_acoustics.cpp
  source_waveform.cpp
  sphere_grid.cpp
  srp_phat.cpp
  srp_correlations.cpp
  front_end.cpp
  gcc_phat.cpp
  hop_stream.cpp
  onset_front_end.cpp
  short_time_energy.cpp
  beam_arrival_timer.cpp
  wav_writer.cpp
  front_end_common.cpp
  geometric_front_end.cpp
  odas_writer.cpp
  paths_json.cpp
  source_signal.cpp
  track.cpp
  wav_source.cpp
  array_recording.cpp
)
add_library(diffloc::sim ALIAS diffloc_sim)
target_link_libraries(diffloc_sim PUBLIC diffloc::core PRIVATE PkgConfig::SNDFILE PkgConfig::FFTW3 diffloc::warnings)
# Nothing here reads errno after a math call; without it sqrt is one instruction, and loops that
# take square roots (SRP-PHAT's phase transform) can handle several values at once.
target_compile_options(diffloc_sim PRIVATE -fno-math-errno)
