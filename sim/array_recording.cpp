#include "sim/array_recording.h"

#include <cmath>
#include <complex>
#include <numeric>
#include <string>

#include "core/error.h"
#include "core/string_format.h"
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

void RecordingChecks::CheckChannels(int channels, int microphones) const {
  if (channels != microphones)
    throw InputError(origin_ + ": " + std::to_string(channels) + " channels, but the array has " +
                     std::to_string(microphones) + " microphones");
}

void RecordingChecks::CheckRate(double rate_hz) const {
  if (!(rate_hz >= 8000 && rate_hz <= 384000))
    throw InputError(origin_ + ": sample rate " + ShortestNumber(rate_hz) +
                     " Hz is outside [8000, 384000]");
  if (rate_hz != std::round(rate_hz))
    throw InputError(origin_ + ": sample rate " + ShortestNumber(rate_hz) +
                     " Hz is not a whole number of hertz");
}

void RecordingChecks::Samples(const double* interleaved, std::size_t frames, int channels) {
  for (std::size_t i = 0; i < frames; ++i)
    for (int c = 0; c < channels; ++c)
      Sample(interleaved[i * channels + c], frames_ + static_cast<long long>(i));
  frames_ += static_cast<long long>(frames);
}

void RecordingChecks::CheckNotSilent() const {
  if (!sound_) throw InputError(origin_ + ": the recording is silent (every sample is zero)");
}

void RecordingChecks::NonFinite(long long frame) const {
  throw InputError(origin_ + ": non-finite sample at frame " + std::to_string(frame));
}

RecordedChannels PrepareArrayRecording(Channels channels, double rate_hz, int expected_channels,
                                       const std::string& origin, double sample_rate_hz) {
  RecordingChecks checks(origin);
  checks.CheckChannels(static_cast<int>(channels.size()), expected_channels);
  checks.CheckRate(rate_hz);
  const std::size_t frames = channels.empty() ? 0 : channels.front().size();
  for (std::size_t c = 1; c < channels.size(); ++c)
    if (channels[c].size() != frames)
      throw InputError(origin + ": channel " + std::to_string(c) + " has " +
                       std::to_string(channels[c].size()) + " samples, channel 0 " +
                       std::to_string(frames));
  for (std::size_t i = 0; i < frames; ++i)
    for (const std::vector<double>& channel : channels)
      checks.Sample(channel[i], static_cast<long long>(i));
  checks.CheckNotSilent();
  RecordedChannels out;
  out.original_rate_hz = rate_hz;
  out.sample_rate_hz = sample_rate_hz;
  out.channels = std::move(channels);
  const int from = static_cast<int>(std::lround(rate_hz));
  const int to = static_cast<int>(std::lround(sample_rate_hz));
  if (from != to)
    for (std::vector<double>& channel : out.channels) channel = Resample(channel, from, to);
  return out;
}

RecordedChannels ReadArrayRecording(const std::filesystem::path& path, int expected_channels,
                                    double sample_rate_hz) {
  const std::string name = path.string();
  const SoundFile file = ReadSoundFile(path);
  // The channel count first: a file with the wrong count is not worth de-interleaving.
  RecordingChecks(name).CheckChannels(file.channels, expected_channels);
  Channels channels(file.channels, std::vector<double>(static_cast<std::size_t>(file.frames)));
  for (long long i = 0; i < file.frames; ++i)
    for (int c = 0; c < file.channels; ++c)
      channels[c][static_cast<std::size_t>(i)] =
          file.interleaved[static_cast<std::size_t>(i) * file.channels + c];
  return PrepareArrayRecording(std::move(channels), file.sample_rate, expected_channels, name,
                               sample_rate_hz);
}

Observations HearRecording(const std::string& kind, FrontEndContext context,
                           const RecordedChannels& recording, std::string* note) {
  const FrontEndType* type = FindFrontEndType(kind);
  if (type == nullptr || type->input != FrontEndInput::kAudio)
    throw InputError("front end '" + kind + "' does not hear audio (" +
                     FrontEndNames(FrontEndInput::kAudio) + ")");
  context.sample_rate_hz = recording.sample_rate_hz;
  if (kind == "onset") {
    // The short frame must hold twice the array's largest inter-microphone delay and be a power
    // of two: a larger array gets the next power of two instead of an error it cannot fix.
    const double largest_delay =
        context.array.Aperture() / context.speed_of_sound * recording.sample_rate_hz;
    int frame = context.onset.frame;
    while (frame < 2 * largest_delay && frame < (1 << 20)) frame *= 2;
    if (frame != context.onset.frame && note != nullptr)
      *note = "onset frames of " + std::to_string(frame) + " samples (asked " +
              std::to_string(context.onset.frame) + "): at least twice the array's largest " +
              "delay, " + StringPrintf("%.1f", largest_delay) + " samples";
    context.onset.frame = frame;
  }
  // Every hop whose frame ends within the recording.
  const long long hop_count =
      recording.channels.empty()
          ? 0
          : static_cast<long long>(recording.channels.front().size()) / context.srp.hop;
  return type->make(context)->HearAudio(recording.channels, hop_count);
}

}  // namespace diffloc
