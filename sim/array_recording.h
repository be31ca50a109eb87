// diffloc: a microphone array's own recording for the front end (`diffloc doa`): every channel,
// at the front end's sample rate, and what an audio front end hears in it.
#pragma once

#include <cmath>
#include <filesystem>
#include <string>
#include <utility>

#include "sim/array_signal.h"
#include "sim/front_end.h"

namespace diffloc {

struct RecordedChannels {
  Channels channels;            // one per microphone, in the file's channel order
  double sample_rate_hz = 0;    // after resampling
  double original_rate_hz = 0;  // the file's
};

// The checks a recording gets however it arrives — whole (ReadArrayRecording,
// PrepareArrayRecording) or in blocks (`doa` on a long file, Python's doa) — with one set of
// messages, each naming `origin`. Every check throws InputError.
class RecordingChecks {
 public:
  explicit RecordingChecks(std::string origin) : origin_(std::move(origin)) {}
  // A channel count other than the array's microphones.
  void CheckChannels(int channels, int microphones) const;
  // A rate outside [8000, 384000] Hz, or not a whole number of hertz.
  void CheckRate(double rate_hz) const;
  // One sample of frame `frame`: a non-finite one names its frame.
  void Sample(double v, long long frame) {
    if (!std::isfinite(v)) NonFinite(frame);
    sound_ |= v != 0.0;
  }
  // `frames` frames of `channels` interleaved samples, following the ones seen so far.
  void Samples(const double* interleaved, std::size_t frames, int channels);
  // Every sample seen was zero.
  void CheckNotSilent() const;

 private:
  [[noreturn]] void NonFinite(long long frame) const;
  std::string origin_;
  long long frames_ = 0;  // seen through Samples
  bool sound_ = false;
};

// Reads any multichannel file libsndfile reads and resamples it to `sample_rate_hz` (band-limited,
// by zero-padding or truncating one whole-signal transform per channel; a file already at that
// rate is left as it is). Throws InputError naming the file for a missing or unreadable file, a
// channel count other than `expected_channels`, a rate below 8 kHz or above 384 kHz, a
// non-finite sample, or silence (every sample zero).
RecordedChannels ReadArrayRecording(const std::filesystem::path& path, int expected_channels,
                                    double sample_rate_hz = 16000.0);

// The same checks and resampling for a recording already in memory (one vector per channel, all
// of one length, at `rate_hz`, a whole number of hertz): what the Python module's `doa` hears.
// `origin` names the recording in the messages, which are ReadArrayRecording's.
RecordedChannels PrepareArrayRecording(Channels channels, double rate_hz, int expected_channels,
                                       const std::string& origin, double sample_rate_hz = 16000.0);

// A robot's recording heard by the audio front end `kind` (a kAudio row of FrontEndTypes()) built
// from `context` (its array, speed of sound, SRP-PHAT and onset settings; the sample rate is the
// recording's): what `diffloc doa` writes. Every hop whose frame ends within the recording. The
// onset kind's short frame grows to the next power of two that holds twice the array's largest
// delay; `note`, when given, then says so. Throws InputError for a kind that does not hear audio.
Observations HearRecording(const std::string& kind, FrontEndContext context,
                           const RecordedChannels& recording, std::string* note = nullptr);

}  // namespace diffloc
