// diffloc: what every microphone of the array records — the source waveform through the room's
// impulse responses, plus sensor noise (DESIGN §6.4).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "sim/impulse_response.h"

namespace diffloc {

using Channels = std::vector<std::vector<double>>;  // [microphone][sample]

// The impulse responses that hold for sound emitted at time t (s). Returning the same object
// for several blocks lets the renderer reuse its spectrum (a static scene has one).
using ImpulseResponseAt = std::function<std::shared_ptr<const ArrayImpulseResponse>(double t)>;

// Renders `source` (pascals at 1 m, sampled at fs) through time-varying impulse responses, one
// per `block_s` of emission time: the source is split by raised-cosine windows of 2·block_s
// centred on t_k = k·block_s (they sum to one, so a static scene is an exact convolution and a
// moving one crossfades without clicks), each part is convolved with ir_at(t_k), and the parts
// add up. Blocks in which the source is silent cost nothing. Output: `mics` channels of the
// source's length.
//
// `stationary` (optional, `mics` microphones) is a part of every response that does not change
// with time, such as a room's diffuse tail: it is convolved with the whole source at once (the
// windows sum to one), so that ir_at need only give the part that does change, which is short.
// The output is that of ir_at(t) + stationary per block, to rounding.
Channels RenderArraySignals(const std::vector<double>& source, double sample_rate_hz, int mics,
                            double block_s, const ImpulseResponseAt& ir_at,
                            const ArrayImpulseResponse* stationary = nullptr);

// Adds independent sensor noise to every channel: Gaussian, with equal energy in each of the 8
// octave bands (the background spectrum the geometric front end assumes), at `level_db` dB SPL in
// all. Deterministic for `seed`.
void AddSensorNoise(double level_db, double sample_rate_hz, std::uint64_t seed, Channels* channels);

// The SNR (dB) of `signal` against `noise` over the samples where `mask` is true (both
// channel sets the same shape): mean power ratio over all channels.
double MeasuredSnrDb(const Channels& signal, const Channels& noise, const std::vector<bool>& mask);

}  // namespace diffloc
