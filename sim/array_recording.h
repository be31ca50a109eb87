// diffloc: reading a microphone array's own recording for the front end (`diffloc doa`): every
// channel, at the front end's sample rate.
#pragma once

#include <filesystem>

#include "sim/array_signal.h"

namespace diffloc {

struct RecordedChannels {
  Channels channels;            // one per microphone, in the file's channel order
  double sample_rate_hz = 0;    // after resampling
  double original_rate_hz = 0;  // the file's
};

// Reads any multichannel file libsndfile reads and resamples it to `sample_rate_hz` (band-limited,
// by zero-padding or truncating one whole-signal transform per channel; a file already at that
// rate is left as it is). Throws InputError naming the file for a missing or unreadable file, a
// channel count other than `expected_channels`, a rate below 8 kHz or above 384 kHz, a
// non-finite sample, or silence (every sample zero).
RecordedChannels ReadArrayRecording(const std::filesystem::path& path, int expected_channels,
                                    double sample_rate_hz = 16000.0);

}  // namespace diffloc
