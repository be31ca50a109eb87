// diffloc: writing the array's recording as a multichannel WAV, so that a real ODAS (or any
// other localizer) can be run on exactly what diffloc's SRP-PHAT heard.
#pragma once

#include <filesystem>

#include "sim/array_signal.h"

namespace diffloc {

// 32-bit float WAV, one channel per microphone, values in pascals (ODAS and most tools take
// float WAV; the scale is kept so that levels can be read back). Written to a temporary file and
// renamed. Throws InputError when the file cannot be written or the channels differ in length.
void WriteMultichannelWav(const std::filesystem::path& path, const Channels& channels,
                          int sample_rate_hz);

}  // namespace diffloc
