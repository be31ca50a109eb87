// diffloc: the microphone array named on the command line (`--array cube[:SIDE]` or
// `--mics mics.yaml`), for `doa` and `odas-config`.
#pragma once

#include <string>

#include "sim/mic_array.h"

namespace diffloc {

// `cube` (0.3 m) or `cube:SIDE` (metres, in [0.02, 5]); or a YAML file
// `microphones: [[x, y, z], …]` — positions in the array frame (the frame of the poses'
// orientation), metres, in channel order. Exactly one of the two must be non-empty. Throws
// InputError naming the option or the file, line and key.
MicArray ArrayFromCommandLine(const std::string& array, const std::string& mics_file);

}  // namespace diffloc
