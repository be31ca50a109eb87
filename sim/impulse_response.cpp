#include "sim/impulse_response.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <random>

#include "core/error.h"
#include "core/option_check.h"
#include "core/seed.h"
#include "sim/band_spectrum.h"
#include "sim/fft.h"

namespace diffloc {
namespace {

constexpr double kPi = std::numbers::pi;

// |H| in dB and the unwrapped excess phase (the path's phase without e^{−ikL}) per band.
void BandResponse(const PropagationPath& path, double speed_of_sound, BandArray* magnitude_db,
                  BandArray* phase) {
  for (int b = 0; b < kNumBands; ++b) {
    (*magnitude_db)[b] = 20.0 * std::log10(std::max(std::abs(path.gain[b]), 1e-12));
    const double k = Wavenumber(b, speed_of_sound);
    double p = std::arg(path.gain[b] * std::polar(1.0, k * path.length_m));
    if (b > 0) p += 2 * kPi * std::round(((*phase)[b - 1] - p) / (2 * kPi));
    (*phase)[b] = p;
  }
}

}  // namespace

bool ImpulseResponseOptions::IsValid(std::string* error) const {
  // Named as in a scenario's frontend.audio.
  const OptionCheck c(error);
  return c.InRange("sample_rate_hz", sample_rate_hz, 8000, 192000) &&
         c.That(filter_taps >= 16 && filter_taps <= 8192 && filter_taps % 2 == 0, "filter_taps",
                filter_taps, "must be even and in [16, 8192]") &&
         c.InRange("max_ir_length_s", max_ir_length_s, 0, 20, true) &&
         c.Positive("speed_of_sound", speed_of_sound);
}

double MicrophoneDelay(const PropagationPath& path, const Vec3& mic_offset_world,
                       double speed_of_sound) {
  return path.delay_s - path.arrival_dir.dot(mic_offset_world) / speed_of_sound;
}

ArrayImpulseResponse PathImpulseResponses(const std::vector<PropagationPath>& paths,
                                          const MicArray& array,
                                          const Eigen::Quaterniond& array_to_world,
                                          const ImpulseResponseOptions& options) {
  const double fs = options.sample_rate_hz;
  const int N = options.filter_taps;
  const double c = options.speed_of_sound;
  ArrayImpulseResponse ir;
  ir.sample_rate_hz = fs;
  ir.lead = N / 2;
  std::vector<Vec3> offsets;
  for (const Vec3& p : array.positions) offsets.push_back(array_to_world * p);
  double last = 0;
  for (const PropagationPath& path : paths)
    for (const Vec3& o : offsets) last = std::max(last, MicrophoneDelay(path, o, c));
  const std::size_t length = static_cast<std::size_t>(std::ceil(last * fs)) + N + 1;
  ir.mics.assign(array.size(), std::vector<double>(length, 0.0));

  RealFft fft(N);
  const int bins = fft.bins();
  std::vector<double> window(N);
  for (int n = 0; n < N; ++n) window[n] = 0.5 - 0.5 * std::cos(2 * kPi * n / N);
  // The filter's bins on the band axis, shared by every path.
  std::vector<BandPosition> at(bins);
  for (int k = 0; k < bins; ++k) at[k] = LocateBand(k * fs / N);
  std::vector<std::complex<double>> shape(bins), spectrum(bins);
  std::vector<double> taps;
  for (const PropagationPath& path : paths) {
    BandArray magnitude_db, phase, magnitude;
    BandResponse(path, c, &magnitude_db, &phase);
    for (int b = 0; b < kNumBands; ++b) magnitude[b] = std::pow(10.0, magnitude_db[b] / 20.0);
    for (int k = 0; k < bins; ++k) {
      // On a band's plateau |H| is that band's own gain; only the crossovers need the power.
      const double crossfade = at[k].crossfade;
      const double gain = crossfade == 0.0 ? magnitude[at[k].lower]
                          : crossfade == 1.0
                              ? magnitude[at[k].lower + 1]
                              : std::pow(10.0, InterpolateBands(magnitude_db, at[k]) / 20.0);
      shape[k] = std::polar(gain, LinearInterpolateBands(phase, at[k]));
    }
    for (int m = 0; m < array.size(); ++m) {
      const double delay = MicrophoneDelay(path, offsets[m], c) * fs;  // samples
      if (!(delay >= 0)) continue;  // a path cannot arrive before it leaves
      const double whole = std::floor(delay);
      const double fraction = delay - whole;
      // Linear phase: the filter's centre at tap N/2 + fraction.
      ApplyLinearPhase(shape.data(), 2 * kPi * (N / 2 + fraction) / N, &spectrum);
      spectrum[0] = spectrum[0].real();
      spectrum[bins - 1] = spectrum[bins - 1].real();
      fft.Inverse(spectrum, &taps);
      // Tap n lands at time whole + n − N/2; with lead = N/2 that is index whole + n.
      std::vector<double>& h = ir.mics[m];
      const std::size_t at = static_cast<std::size_t>(whole);
      const int count =
          static_cast<int>(std::min<std::size_t>(N, h.size() - std::min(at, h.size())));
      for (int n = 0; n < count; ++n) h[at + n] += window[n] * taps[n];
    }
  }
  return ir;
}

std::vector<double> DiffuseTail(const RoomAcoustics& room, std::size_t length,
                                const ImpulseResponseOptions& options, std::uint64_t seed) {
  const double fs = options.sample_rate_hz;
  std::vector<double> tail(length, 0.0);
  if (length < 2) return tail;
  const int n = RealFft::NextPowerOfTwo(static_cast<int>(length));
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(
      0.0, std::sqrt(4 * kPi * options.speed_of_sound / (room.volume_m3 * fs)));
  RealFft fft(n);
  std::vector<double> noise(n), part;
  std::vector<std::complex<double>> band;
  std::vector<BandPosition> at(fft.bins());
  for (int k = 0; k < fft.bins(); ++k) at[k] = LocateBand(k * fs / n);
  for (int b = 0; b < kNumBands; ++b) {
    // Independent noise per band, shaped by M_b: the energies add to the white level at every
    // frequency (Σ_b M_b² = 1), each decaying at its own band's rate.
    for (double& x : noise) x = gauss(rng);
    fft.Forward(noise, &band);
    for (int k = 0; k < fft.bins(); ++k) band[k] *= BandWeight(b, at[k]);
    fft.Inverse(band, &part);
    // Amplitude decays by 60 dB over T60: 10^(−3 t / T60).
    const double rate = std::isfinite(room.t60_s[b]) ? -3.0 * std::log(10.0) / room.t60_s[b] : 0.0;
    for (std::size_t i = 0; i < length; ++i) tail[i] += part[i] * std::exp(rate * i / fs);
  }
  return tail;
}

RoomImpulseResponder::RoomImpulseResponder(const MicArray& array, const RoomAcoustics& room,
                                           const ImpulseResponseOptions& options,
                                           std::uint64_t seed)
    : array_(array), options_(options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("impulse response: " + why);
  if (!array.IsValid(&why)) throw InputError("microphone array: " + why);
  tail_.sample_rate_hz = options.sample_rate_hz;
  if (!options.diffuse_tail) return;
  double t60 = 0;
  for (double t : room.t60_s) t60 = std::max(t60, t);
  const double seconds = std::min(t60, options.max_ir_length_s);
  const std::size_t length = static_cast<std::size_t>(std::ceil(seconds * options.sample_rate_hz));
  // One independent stream per microphone (all 64 bits of `seed` count).
  for (int m = 0; m < array.size(); ++m)
    tail_.mics.push_back(DiffuseTail(room, length, options, MixSeed(MixSeed(seed) ^ (m + 1))));
}

RoomImpulseResponder::FadeIn RoomImpulseResponder::FadeInFor(
    const std::vector<PropagationPath>& paths) {
  int top_order = -1;
  FadeIn fade;
  for (const PropagationPath& p : paths) {
    fade.end = std::max(fade.end, p.delay_s);
    if (p.order > top_order) {
      top_order = p.order;
      fade.start = p.delay_s;
    } else if (p.order == top_order) {
      fade.start = std::min(fade.start, p.delay_s);
    }
  }
  return fade;
}

double RoomImpulseResponder::FadeIn::operator()(double t) const {
  if (t <= start) return 0.0;
  if (t < end) return 0.5 - 0.5 * std::cos(kPi * (t - start) / (end - start));
  return 1.0;
}

ArrayImpulseResponse RoomImpulseResponder::operator()(
    const std::vector<PropagationPath>& paths, const Eigen::Quaterniond& array_to_world) const {
  ArrayImpulseResponse ir = PathImpulseResponses(paths, array_, array_to_world, options_);
  if (tail_.mics.empty()) return ir;
  const double fs = options_.sample_rate_hz;
  const FadeIn fade = FadeInFor(paths);
  const std::size_t length = std::max(ir.length(), tail_.length() + ir.lead);
  for (int m = 0; m < array_.size(); ++m) {
    std::vector<double>& h = ir.mics[m];
    h.resize(length, 0.0);
    const std::vector<double>& tail = tail_.mics[m];
    for (std::size_t i = 0; i < tail.size(); ++i) h[i + ir.lead] += fade(i / fs) * tail[i];
  }
  return ir;
}

ArrayImpulseResponse RoomImpulseResponder::Early(const std::vector<PropagationPath>& paths,
                                                 const Eigen::Quaterniond& array_to_world) const {
  ArrayImpulseResponse ir = PathImpulseResponses(paths, array_, array_to_world, options_);
  if (tail_.mics.empty()) return ir;
  const double fs = options_.sample_rate_hz;
  const FadeIn fade = FadeInFor(paths);
  // The tail's samples before the fade reaches 1 (t < end): Tail() adds them in full, so the
  // early part takes back (1 − fade) of each.
  const std::size_t held =
      std::min(tail_.length(), static_cast<std::size_t>(std::ceil(fade.end * fs)) + 1);
  const std::size_t length = std::max(ir.length(), held + ir.lead);
  for (int m = 0; m < array_.size(); ++m) {
    std::vector<double>& h = ir.mics[m];
    h.resize(length, 0.0);
    const std::vector<double>& tail = tail_.mics[m];
    for (std::size_t i = 0; i < held; ++i) h[i + ir.lead] -= (1.0 - fade(i / fs)) * tail[i];
  }
  return ir;
}

}  // namespace diffloc
