// diffloc: room impulse responses at every microphone of the array, from the propagation paths
// (DESIGN §6.4, signal-level front end).
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "core/propagation_paths.h"
#include "sim/mic_array.h"
#include "sim/room_acoustics.h"

namespace diffloc {

struct ImpulseResponseOptions {
  double sample_rate_hz = 16000;  // ODAS's rate
  // Each path's 8-band gain becomes a linear-phase FIR of this many taps (Hann-windowed, 64 ms),
  // which resolves the 63 Hz band (bins of fs/taps = 16 Hz; the window blurs by about two)
  // and delays by any fraction of a sample.
  int filter_taps = 1024;
  bool diffuse_tail = true;
  // The response stops here (the tail of a very live room would otherwise run on).
  double max_ir_length_s = 2.0;
  double speed_of_sound = kDefaultSpeedOfSound;

  bool IsValid(std::string* error) const;
};

// One impulse response per microphone, in pascals at the microphone per unit source at 1 m
// (a path of length L with no loss gives 1/L). Sample n is the time (n − lead) / fs after
// emission: `lead` samples ahead of t = 0 hold the start of the linear-phase filters.
struct ArrayImpulseResponse {
  double sample_rate_hz = 16000;
  int lead = 0;
  std::vector<std::vector<double>> mics;

  std::size_t length() const { return mics.empty() ? 0 : mics.front().size(); }
};

// The delay of `path` at microphone offset `mic` (world frame, from the array's centre): the
// plane wave arriving from path.arrival_dir reaches a microphone further towards it earlier,
// τ_m = τ − (u · p_m)/c. The array (0.3 m) is small beside the paths (metres).
double MicrophoneDelay(const PropagationPath& path, const Vec3& mic_offset_world,
                       double speed_of_sound);

// Explicit paths only: each path's band gains, with the propagation phase e^{−ikL} taken out,
// give |H(f)| (dB interpolated between band centres) and the excess phase arg H(f) (unwrapped,
// interpolated linearly); the filter is delayed to that microphone's τ_m. `array_to_world` rotates
// the microphone offsets into the world frame. The response is long enough for the last path.
ArrayImpulseResponse PathImpulseResponses(const std::vector<PropagationPath>& paths,
                                          const MicArray& array,
                                          const Eigen::Quaterniond& array_to_world,
                                          const ImpulseResponseOptions& options);

// The diffuse late tail of one microphone: Gaussian noise whose band b decays as
// 10^(−3 t / T60_b) in amplitude, with the level of a diffuse field, E[h²] = 4πc / (V fs) per
// sample at t = 0 (the density of image sources of a room of volume V, each at 1/(ct)).
// `length` samples from t = 0, deterministic for `seed`; independent across seeds.
std::vector<double> DiffuseTail(const RoomAcoustics& room, std::size_t length,
                                const ImpulseResponseOptions& options, std::uint64_t seed);

// Everything: the explicit paths, plus (with options.diffuse_tail) an independent tail per
// microphone faded in by a raised cosine from the first path of the highest order found to the
// last path (where the explicit image series stops being complete). The tails are drawn once
// (they are the room's, not the paths'), so a moving scene's responses share them.
class RoomImpulseResponder {
 public:
  // Throws InputError for invalid options or array. `seed` draws the tails.
  RoomImpulseResponder(const MicArray& array, const RoomAcoustics& room,
                       const ImpulseResponseOptions& options, std::uint64_t seed);

  // Length: up to the last path, and with the tail until every band has decayed by 60 dB (at
  // most max_ir_length_s).
  ArrayImpulseResponse operator()(const std::vector<PropagationPath>& paths,
                                  const Eigen::Quaterniond& array_to_world) const;

  // The same response in two parts, for a renderer that convolves the whole source with the
  // tail once (RenderArraySignals' `stationary`) instead of once per emission block: Early() is
  // what changes with the paths (the explicit paths, minus the share of the tail that the
  // fade-in holds back, so it is only as long as the paths), and Tail() the tails, the same for
  // every call. Early() + Tail() = operator()'s response, to rounding.
  ArrayImpulseResponse Early(const std::vector<PropagationPath>& paths,
                             const Eigen::Quaterniond& array_to_world) const;
  // One tail per microphone, lead 0 (sample n is the time n / fs); no microphones without
  // options.diffuse_tail.
  const ArrayImpulseResponse& Tail() const { return tail_; }

  const MicArray& array() const { return array_; }
  const ImpulseResponseOptions& options() const { return options_; }

 private:
  // The fade-in's weight of the tail at time t (s) after emission, for these paths: 0 until
  // the first path of the highest order, a raised cosine up to the last path, then 1.
  struct FadeIn {
    double start = 0, end = 0;
    double operator()(double t) const;
  };
  static FadeIn FadeInFor(const std::vector<PropagationPath>& paths);

  MicArray array_;
  ImpulseResponseOptions options_;
  ArrayImpulseResponse tail_;
};

}  // namespace diffloc
