#include "sim/array_recording.h"

#include <sndfile.h>

#include <cmath>
#include <complex>
#include <string>

#include "core/error.h"
#include "sim/fft.h"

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
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(name + ": no such file");
  SF_INFO info{};
  SNDFILE* file = sf_open(name.c_str(), SFM_READ, &info);
  if (!file) throw InputError(name + ": cannot read audio: " + sf_strerror(nullptr));
  if (info.channels != expected_channels) {
    sf_close(file);
    throw InputError(name + ": " + std::to_string(info.channels) + " channels, but the array has " +
                     std::to_string(expected_channels) + " microphones");
  }
  if (info.samplerate < 8000 || info.samplerate > 384000) {
    sf_close(file);
    throw InputError(name + ": sample rate " + std::to_string(info.samplerate) +
                     " Hz is outside [8000, 384000]");
  }
  std::vector<double> interleaved(static_cast<std::size_t>(info.frames) * info.channels);
  const sf_count_t read = sf_readf_double(file, interleaved.data(), info.frames);
  sf_close(file);
  if (read <= 0) throw InputError(name + ": no audio samples");
  RecordedChannels out;
  out.original_rate_hz = info.samplerate;
  out.sample_rate_hz = sample_rate_hz;
  out.channels.assign(info.channels, std::vector<double>(static_cast<std::size_t>(read)));
  bool sound = false;
  for (sf_count_t i = 0; i < read; ++i)
    for (int c = 0; c < info.channels; ++c) {
      const double v = interleaved[static_cast<std::size_t>(i) * info.channels + c];
      if (!std::isfinite(v))
        throw InputError(name + ": non-finite sample at frame " + std::to_string(i));
      sound |= v != 0.0;
      out.channels[c][static_cast<std::size_t>(i)] = v;
    }
  if (!sound) throw InputError(name + ": the recording is silent (every sample is zero)");
  if (info.samplerate != static_cast<int>(std::lround(sample_rate_hz)))
    for (std::vector<double>& channel : out.channels)
      channel = Resample(channel, info.samplerate, sample_rate_hz);
  return out;
}

}  // namespace diffloc
