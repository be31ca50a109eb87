// diffloc: what the source emits as a waveform, for the signal-level front end (DESIGN §6.3,
// §6.4). Pressures in pascals at 1 m; all deterministic for a seed.
#pragma once

#include <cstdint>
#include <vector>

#include "sim/source_signal.h"
#include "sim/wav_source.h"

namespace diffloc {

// Claps: each active interval is a noise burst with the class's octave-band spectrum (the clap
// class peaks in the 2 kHz band and stays within 4 dB of it up to 4 kHz: a hand clap's
// 2–2.5 kHz peak), a 0.5 ms attack and an exponential decay with a time constant of a sixth of
// the burst; a new noise draw per clap.
std::vector<double> ClapWaveform(const Activity& activity, const SignalClass& signal,
                                 double duration_s, double sample_rate_hz, std::uint64_t seed);

// Speech: a glottal pulse train (pitch per talk spurt 100–130 Hz for `speech_male`, 220–280 Hz
// for `speech_female`, falling 10 % over it, 1 % jitter), tilted by −12 dB/octave and radiated by
// the lips (+6 dB/octave), through three formant resonators that glide between vowels (/a e i o
// u/ of a male or a female voice) every 120–250 ms syllable, with a little aspiration noise;
// silent in the pauses, with 10 ms ramps.
std::vector<double> SpeechWaveform(const Activity& activity, const SignalClass& signal,
                                   double duration_s, double sample_rate_hz, std::uint64_t seed);

// A recording resampled to `sample_rate_hz` (windowed-sinc) and looped over the duration, at
// its own scale (calibrate it with CalibrateLevel over its active intervals).
std::vector<double> RecordingWaveform(const MonoAudio& audio, double duration_s,
                                      double sample_rate_hz);

// Scales `x` so that its RMS over the active intervals is the level `level_db` (dB SPL re
// 20 µPa). Returns false when it is silent there.
bool CalibrateLevel(const Activity& activity, double level_db, double sample_rate_hz,
                    std::vector<double>* x);

}  // namespace diffloc
