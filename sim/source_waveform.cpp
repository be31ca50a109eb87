#include "sim/source_waveform.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>

#include "core/error.h"
#include "sim/band_spectrum.h"
#include "sim/fft.h"

namespace diffloc {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kReferencePressure = 20e-6;  // Pa

std::size_t Samples(double seconds, double fs) {
  return static_cast<std::size_t>(std::max(0.0, std::floor(seconds * fs + 0.5)));
}

// Second-order resonator at f with bandwidth bw (Hz), unity gain at DC (a formant).
struct Resonator {
  double a1 = 0, a2 = 0, g = 1, y1 = 0, y2 = 0;
  void Set(double f, double bw, double fs) {
    const double r = std::exp(-kPi * bw / fs);
    a1 = 2 * r * std::cos(2 * kPi * f / fs);
    a2 = -r * r;
    g = 1 - a1 - a2;
  }
  double operator()(double x) {
    const double y = g * x + a1 * y1 + a2 * y2;
    y2 = y1;
    y1 = y;
    return y;
  }
};

}  // namespace

bool CalibrateLevel(const Activity& activity, double level_db, double fs, std::vector<double>* x) {
  double energy = 0;
  std::size_t count = 0;
  for (const auto& [a, b] : activity.intervals()) {
    for (std::size_t i = Samples(a, fs); i < std::min(x->size(), Samples(b, fs)); ++i) {
      energy += (*x)[i] * (*x)[i];
      ++count;
    }
  }
  if (count == 0 || !(energy > 0)) return false;
  const double target = kReferencePressure * std::pow(10.0, level_db / 20.0);
  const double scale = target / std::sqrt(energy / count);
  for (double& v : *x) v *= scale;
  return true;
}

std::vector<double> ClapWaveform(const Activity& activity, const SignalClass& signal,
                                 double duration_s, double fs, std::uint64_t seed) {
  std::vector<double> x(Samples(duration_s, fs), 0.0);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss;
  std::vector<double> burst;
  std::vector<std::complex<double>> spectrum;
  for (const auto& [a, b] : activity.intervals()) {
    const std::size_t start = Samples(a, fs), end = std::min(x.size(), Samples(b, fs));
    if (end <= start + 1) continue;
    const std::size_t n = end - start;
    RealFft fft(RealFft::NextPowerOfTwo(static_cast<int>(n)));
    burst.assign(fft.size(), 0.0);
    for (std::size_t i = 0; i < n; ++i) burst[i] = gauss(rng);
    fft.Forward(burst, &spectrum);
    // The profile is energy per octave band; per hertz that is the profile over f.
    for (int k = 0; k < fft.bins(); ++k) {
      const double f = std::max(k * fs / fft.size(), kBandCentresHz[0]);
      spectrum[k] *= std::sqrt(std::pow(10.0, InterpolateBands(signal.profile_db, f) / 10.0) / f);
    }
    fft.Inverse(spectrum, &burst);
    const double attack = 0.0005 * fs, decay = (b - a) / 6.0 * fs;
    for (std::size_t i = 0; i < n; ++i) {
      const double envelope = std::min(1.0, i / attack) * std::exp(-(i / decay));
      x[start + i] = burst[i] * envelope;
    }
  }
  if (!CalibrateLevel(activity, signal.level_db, fs, &x))
    throw InputError("clap: the source is never active");
  return x;
}

namespace {

// What sets one voice apart: its pitch at the start of a spurt (uniform in [f0_min, f0_min +
// f0_spread], falling 10 % over the spurt), and its formants F1, F2, F3 (Hz) of /a e i o u/ with
// their bandwidths.
struct Voice {
  double f0_min, f0_spread;
  std::array<std::array<double, 3>, 5> vowels;
  std::array<double, 3> bandwidths;
};

// Peterson & Barney (1952): the men's and the women's averages.
constexpr Voice kMaleVoice{
    100,
    30,
    {{{730, 1090, 2440}, {530, 1840, 2480}, {270, 2290, 3010}, {570, 840, 2410}, {300, 870, 2240}}},
    {80, 100, 140}};
constexpr Voice kFemaleVoice{
    220,
    60,
    {{{850, 1220, 2810}, {610, 2330, 2990}, {310, 2790, 3310}, {590, 920, 2710}, {370, 950, 2670}}},
    {90, 110, 160}};

}  // namespace

std::vector<double> SpeechWaveform(const Activity& activity, const SignalClass& signal,
                                   double duration_s, double fs, std::uint64_t seed) {
  const Voice& voice = signal.kind == SignalKind::kSpeechFemale ? kFemaleVoice : kMaleVoice;
  const std::array<std::array<double, 3>, 5>& kVowels = voice.vowels;
  const std::array<double, 3>& kBandwidths = voice.bandwidths;
  std::vector<double> x(Samples(duration_s, fs), 0.0);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform;
  std::normal_distribution<double> gauss;
  for (const auto& [a, b] : activity.intervals()) {
    const std::size_t start = Samples(a, fs), end = std::min(x.size(), Samples(b, fs));
    if (end <= start) continue;
    const double f0_start = voice.f0_min + voice.f0_spread * uniform(rng);
    std::array<Resonator, 3> formants;
    double tilt1 = 0, tilt2 = 0, previous = 0, phase = 0;
    const double tilt = std::exp(-2 * kPi * 100 / fs);  // two poles at 100 Hz: −12 dB/octave
    // Syllables: a vowel target each, the formants gliding to it over the first 40 ms.
    std::array<double, 3> current = kVowels[0], target = kVowels[rng() % 5];
    double syllable_end = 0, syllable_length = 0, syllable_start = 0;
    const double ramp = 0.010 * fs;
    for (std::size_t i = start; i < end; ++i) {
      const double t = (i - start) / fs, T = (end - start) / fs;
      if (t >= syllable_end) {
        current = target;
        target = kVowels[rng() % 5];
        syllable_start = t;
        syllable_length = 0.12 + 0.13 * uniform(rng);
        syllable_end = t + syllable_length;
      }
      const double glide = std::min(1.0, (t - syllable_start) / 0.04);
      if ((i - start) % 32 == 0)
        for (int k = 0; k < 3; ++k)
          formants[k].Set(current[k] + glide * (target[k] - current[k]), kBandwidths[k], fs);
      // Glottal pulses: one per pitch period, the period jittered by 1 %.
      const double f0 = f0_start * (1.0 - 0.1 * t / std::max(T, 1e-9));
      phase += f0 / fs;
      double pulse = 0;
      if (phase >= 1.0) {
        phase -= 1.0 + 0.01 * gauss(rng);
        pulse = 1.0;
      }
      tilt1 = (1 - tilt) * pulse + tilt * tilt1;
      tilt2 = (1 - tilt) * tilt1 + tilt * tilt2;
      double v = tilt2 + 0.002 * gauss(rng);  // aspiration
      for (Resonator& r : formants) v = r(v);
      const double lips = v - previous;  // radiation: +6 dB/octave
      previous = v;
      // Syllable envelope (a dip between syllables) and the spurt's 10 ms ramps.
      const double s = (t - syllable_start) / syllable_length;
      const double syllable = 0.4 + 0.6 * std::sin(kPi * std::clamp(s, 0.0, 1.0));
      const double edge = std::min({1.0, (i - start) / ramp, (end - i) / ramp});
      x[i] = lips * syllable * edge;
    }
  }
  if (!CalibrateLevel(activity, signal.level_db, fs, &x))
    throw InputError("speech: the source is never active");
  return x;
}

std::vector<double> RecordingWaveform(const MonoAudio& audio, double duration_s, double fs) {
  if (audio.samples.empty() || audio.sample_rate <= 0) throw InputError("recording: no samples");
  // Windowed-sinc resampling (16 zero crossings each side, Hann), cut off below both Nyquists.
  const double ratio = audio.sample_rate / fs;
  const double cutoff = 0.95 * std::min(1.0, 1.0 / ratio);  // in units of the input's Nyquist
  constexpr int kHalf = 16;
  const double reach = kHalf / cutoff;
  const std::size_t period = static_cast<std::size_t>(std::floor(audio.samples.size() / ratio));
  if (period == 0) throw InputError("recording: shorter than one output sample");
  std::vector<double> one(period);
  const long long n_in = static_cast<long long>(audio.samples.size());
  for (std::size_t i = 0; i < period; ++i) {
    const double centre = i * ratio;
    double sum = 0;
    for (long long j = static_cast<long long>(std::ceil(centre - reach));
         j <= static_cast<long long>(std::floor(centre + reach)); ++j) {
      if (j < 0 || j >= n_in) continue;
      const double d = j - centre;
      const double arg = cutoff * d;
      const double sinc = std::abs(arg) < 1e-12 ? 1.0 : std::sin(kPi * arg) / (kPi * arg);
      const double window = 0.5 + 0.5 * std::cos(kPi * d / reach);
      sum += audio.samples[static_cast<std::size_t>(j)] * cutoff * sinc * window;
    }
    one[i] = sum;
  }
  std::vector<double> x(Samples(duration_s, fs));
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = one[i % period];
  return x;
}

}  // namespace diffloc
