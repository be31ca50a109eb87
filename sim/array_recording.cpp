#include "sim/array_recording.h"

#include <cmath>
#include <complex>
#include <numeric>
#include <string>

#include "core/error.h"
#include "sim/fft.h"
#include "sim/wav_source.h"

namespace diffloc {
namespace {

// x resampled by the ratio to/from (whole hertz): its spectrum, cut or zero-padded, transformed
// back. Both transform lengths must be exact and even — n for the input, m = n · to/from for the
// output — or the output's rate is off by the rounding of m and the signal drifts along its time
// axis (a 0.5 s file at 48 kHz padded to 2^15 drifted 1.5 samples by its end). So n is a multiple
// of 2 · from/g, g = gcd(from, to), with x zero-padded to it.
std::vector<double> Resample(const std::vector<double>& x, int from, int to) {
  const int g = std::gcd(from, to);
  const int q = from / g, p = to / g;
  const int blocks = RealFft::NextPowerOfTwo(static_cast<int>((x.size() + 2 * q - 1) / (2 * q)));
  const int n = 2 * q * blocks, m = 2 * p * blocks;
  RealFft forward(n), inverse(m);
  std::vector<std::complex<double>> X, Y(inverse.bins(), {0.0, 0.0});
  forward.Forward(x, &X);
  const int keep = std::min(forward.bins(), inverse.bins());
  for (int k = 0; k < keep; ++k) Y[k] = X[k] * (static_cast<double>(m) / n);
  if (keep == inverse.bins()) Y[keep - 1] = {Y[keep - 1].real(), 0.0};  // a real Nyquist bin
  std::vector<double> y;
  inverse.Inverse(Y, &y);
  y.resize(x.size() * static_cast<std::size_t>(p) / static_cast<std::size_t>(q));
  return y;
}

}  // namespace

RecordedChannels ReadArrayRecording(const std::filesystem::path& path, int expected_channels,
                                    double sample_rate_hz) {
  const std::string name = path.string();
  const SoundFile file = ReadSoundFile(path);
  if (file.channels != expected_channels)
    throw InputError(name + ": " + std::to_string(file.channels) + " channels, but the array has " +
                     std::to_string(expected_channels) + " microphones");
  if (file.sample_rate < 8000 || file.sample_rate > 384000)
    throw InputError(name + ": sample rate " + std::to_string(file.sample_rate) +
                     " Hz is outside [8000, 384000]");
  RecordedChannels out;
  out.original_rate_hz = file.sample_rate;
  out.sample_rate_hz = sample_rate_hz;
  out.channels.assign(file.channels, std::vector<double>(static_cast<std::size_t>(file.frames)));
  bool sound = false;
  for (long long i = 0; i < file.frames; ++i)
    for (int c = 0; c < file.channels; ++c) {
      const double v = file.interleaved[static_cast<std::size_t>(i) * file.channels + c];
      if (!std::isfinite(v))
        throw InputError(name + ": non-finite sample at frame " + std::to_string(i));
      sound |= v != 0.0;
      out.channels[c][static_cast<std::size_t>(i)] = v;
    }
  if (!sound) throw InputError(name + ": the recording is silent (every sample is zero)");
  const int rate = static_cast<int>(std::lround(sample_rate_hz));
  if (file.sample_rate != rate)
    for (std::vector<double>& channel : out.channels)
      channel = Resample(channel, file.sample_rate, rate);
  return out;
}

}  // namespace diffloc
