#include "sim/array_recording.h"

#include <cmath>
#include <complex>
#include <string>

#include "core/error.h"
#include "sim/fft.h"
#include "sim/wav_source.h"

namespace diffloc {
namespace {

// x resampled by the ratio to/from: its spectrum, cut or zero-padded, transformed back.
std::vector<double> Resample(const std::vector<double>& x, double from, double to) {
  const int n = RealFft::NextPowerOfTwo(static_cast<int>(x.size()));
  const int m = std::max(2, static_cast<int>(std::lround(n * to / from)) & ~1);
  RealFft forward(n), inverse(m);
  std::vector<std::complex<double>> X, Y(inverse.bins(), {0.0, 0.0});
  forward.Forward(x, &X);
  const int keep = std::min(forward.bins(), inverse.bins());
  for (int k = 0; k < keep; ++k) Y[k] = X[k] * (static_cast<double>(m) / n);
  if (keep == inverse.bins()) Y[keep - 1] = {Y[keep - 1].real(), 0.0};  // a real Nyquist bin
  std::vector<double> y;
  inverse.Inverse(Y, &y);
  y.resize(static_cast<std::size_t>(std::floor(x.size() * to / from)));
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
  if (file.sample_rate != static_cast<int>(std::lround(sample_rate_hz)))
    for (std::vector<double>& channel : out.channels)
      channel = Resample(channel, file.sample_rate, sample_rate_hz);
  return out;
}

}  // namespace diffloc
