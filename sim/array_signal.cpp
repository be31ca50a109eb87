#include "sim/array_signal.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <map>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

#include "sim/band_spectrum.h"
#include "sim/fft.h"

namespace diffloc {
namespace {

constexpr double kPi = std::numbers::pi;

// out[m] += source * response.mics[m] over the source's length, by overlap-add: segments of the
// source as long as the response, transformed once for every microphone; silent segments skipped.
void AddConvolution(const std::vector<double>& source, const ArrayImpulseResponse& response,
                    Channels* out) {
  const long long n = static_cast<long long>(source.size());
  const long long length = static_cast<long long>(response.length());
  if (length == 0 || n == 0) return;
  const int size = RealFft::NextPowerOfTwo(static_cast<int>(2 * length));
  const long long segment = size - length + 1;
  RealFft fft(size);
  std::vector<std::vector<std::complex<double>>> spectra(response.mics.size());
  for (std::size_t m = 0; m < spectra.size(); ++m) fft.Forward(response.mics[m], &spectra[m]);
  std::vector<std::complex<double>> X, Y;
  std::vector<double> y;
  for (long long first = 0; first < n; first += segment) {
    const long long count = std::min(segment, n - first);
    const double* part = source.data() + first;
    if (std::all_of(part, part + count, [](double v) { return v == 0.0; })) continue;
    fft.Forward(part, static_cast<int>(count), &X);
    Y.resize(X.size());
    for (std::size_t m = 0; m < spectra.size(); ++m) {
      for (std::size_t b = 0; b < X.size(); ++b) Y[b] = X[b] * spectra[m][b];
      fft.Inverse(Y, &y);
      // y[j] is the time first + j − lead.
      std::vector<double>& channel = (*out)[m];
      for (long long j = 0; j < size; ++j) {
        const long long i = first + j - response.lead;
        if (i >= 0 && i < n) channel[i] += y[j];
      }
    }
  }
}

}  // namespace

Channels RenderArraySignals(const std::vector<double>& source, double fs, int mics, double block_s,
                            const ImpulseResponseAt& ir_at,
                            const ArrayImpulseResponse* stationary) {
  const long long n = static_cast<long long>(source.size());
  Channels out(mics, std::vector<double>(source.size(), 0.0));
  if (stationary != nullptr && !stationary->mics.empty()) {
    if (static_cast<int>(stationary->mics.size()) != mics)
      throw std::invalid_argument("RenderArraySignals: the stationary response has " +
                                  std::to_string(stationary->mics.size()) + " microphones, not " +
                                  std::to_string(mics));
    AddConvolution(source, *stationary, &out);
  }
  const long long B = std::max<long long>(1, std::llround(block_s * fs));
  // The spectra of the last impulse response, per transform size.
  std::shared_ptr<const ArrayImpulseResponse> cached;
  int cached_size = 0;
  std::vector<std::vector<std::complex<double>>> cached_spectra;
  std::map<int, std::unique_ptr<RealFft>> ffts;
  std::vector<double> part, y;
  std::vector<std::complex<double>> X, Y;
  for (long long k = 0; (k - 1) * B < n; ++k) {
    // Window w_k(i) = sin²(π (i − (k−1)B) / 2B) over [(k−1)B, (k+1)B); w_0 = 1 at i = 0.
    const long long first = std::max<long long>(0, (k - 1) * B);
    const long long last = std::min(n, (k + 1) * B);
    if (last <= first) continue;
    part.assign(last - first, 0.0);
    bool silent = true;
    for (long long i = first; i < last; ++i) {
      const double s = std::sin(0.5 * kPi * (i - (k - 1) * B) / B);
      part[i - first] = source[i] * s * s;
      silent = silent && part[i - first] == 0.0;
    }
    if (silent) continue;
    const std::shared_ptr<const ArrayImpulseResponse> ir = ir_at(static_cast<double>(k * B) / fs);
    const int size = RealFft::NextPowerOfTwo(static_cast<int>(part.size() + ir->length()));
    auto& fft = ffts[size];
    if (!fft) fft = std::make_unique<RealFft>(size);
    if (ir != cached || size != cached_size) {
      cached_spectra.assign(mics, {});
      for (int m = 0; m < mics; ++m) fft->Forward(ir->mics[m], &cached_spectra[m]);
      cached = ir;
      cached_size = size;
    }
    fft->Forward(part, &X);
    for (int m = 0; m < mics; ++m) {
      Y.resize(X.size());
      for (std::size_t b = 0; b < X.size(); ++b) Y[b] = X[b] * cached_spectra[m][b];
      fft->Inverse(Y, &y);
      // y[j] is the time first + j − lead.
      for (int j = 0; j < size; ++j) {
        const long long i = first + j - ir->lead;
        if (i >= 0 && i < n) out[m][i] += y[j];
      }
    }
  }
  return out;
}

void AddSensorNoise(double level_db, double fs, std::uint64_t seed, Channels* channels) {
  if (channels->empty() || channels->front().empty()) return;
  const std::size_t n = channels->front().size();
  // White noise through one shaping filter of kTaps taps (overlap-add), not one transform of the
  // whole recording: the cost grows with the recording's length, not with its next power of two.
  constexpr int kTaps = 4096;
  RealFft fft(kTaps);
  // The filter's magnitude: per hertz, band b's share is M_b(f)² over the band's width (one
  // octave ≈ f_b ln 2), so every band holds the same energy. Zero phase, centred on tap
  // kTaps / 2 (the response's lead) and Hann-windowed.
  std::vector<std::complex<double>> shape(fft.bins(), 0.0);
  for (int k = 1; k < fft.bins(); ++k) {
    const BandPosition at = LocateBand(k * fs / kTaps);
    double density = 0;
    for (int b = 0; b < kNumBands; ++b) {
      const double w = BandWeight(b, at);
      density += w * w / (kBandCentresHz[b] * std::log(2.0));
    }
    shape[k] = std::polar(std::sqrt(density), -kPi * k);  // e^{−jωN/2}: a delay of N/2 taps
  }
  ArrayImpulseResponse filter;
  filter.sample_rate_hz = fs;
  filter.lead = kTaps / 2;
  filter.mics.resize(1);
  fft.Inverse(shape, &filter.mics[0]);
  for (int t = 0; t < kTaps; ++t) filter.mics[0][t] *= 0.5 - 0.5 * std::cos(2 * kPi * t / kTaps);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss;
  const double rms = 20e-6 * std::pow(10.0, level_db / 20.0);
  // kTaps / 2 more samples either side, so that every kept sample has the filter's whole support.
  const std::size_t margin = kTaps / 2;
  std::vector<double> white(n + 2 * margin);
  Channels shaped(1);
  for (std::vector<double>& channel : *channels) {
    for (double& v : white) v = gauss(rng);
    shaped[0].assign(white.size(), 0.0);  // one buffer for every channel: no new pages
    AddConvolution(white, filter, &shaped);
    const double* noise = shaped[0].data() + margin;
    double energy = 0;
    for (std::size_t i = 0; i < n; ++i) energy += noise[i] * noise[i];
    const double scale = energy > 0 ? rms / std::sqrt(energy / n) : 0.0;
    for (std::size_t i = 0; i < n; ++i) channel[i] += scale * noise[i];
  }
}

double MeasuredSnrDb(const Channels& signal, const Channels& noise, const std::vector<bool>& mask) {
  double s = 0, v = 0;
  for (std::size_t m = 0; m < signal.size(); ++m)
    for (std::size_t i = 0; i < signal[m].size() && i < mask.size(); ++i)
      if (mask[i]) {
        s += signal[m][i] * signal[m][i];
        v += noise[m][i] * noise[m][i];
      }
  return 10 * std::log10(std::max(s, 1e-300) / std::max(v, 1e-300));
}

}  // namespace diffloc
