// diffloc: writing directions of arrival in ODAS's SSL JSON format (DESIGN §5.3), so that real
// ODAS output and ours are interchangeable.
#pragma once

#include <string>
#include <vector>

#include "sim/geometric_front_end.h"

namespace diffloc {

struct OdasFrame {
  long long time_stamp = 0;  // hop index
  std::vector<ObservedDirection> sources;
  // An onset's arrivals (DESIGN §6.5): written as they are, without empty slots.
  bool onset = false;
};

// One JSON object per hop, newline-separated, as ODAS's SSL sink writes them:
// {"timeStamp": 12, "src": [{"x": …, "y": …, "z": …, "E": …}, …]}. Each frame lists exactly
// `slots` entries; unused ones are zero vectors with E = 0, as ODAS writes them. An onset frame
// lists its arrivals only, each with "delay_ms"; so does any direction that carries a delay, and
// a direction with a spread carries "spread_deg" (an optional field: readers that do not know it
// ignore it).
// The hops and the onsets' objects (each in time order) as one stream: an onset's object right
// after its hop's.
std::vector<OdasFrame> InterleaveOnsetFrames(const std::vector<OdasFrame>& hops,
                                             const std::vector<OdasFrame>& onset_frames);

std::string WriteOdasSsl(const std::vector<OdasFrame>& frames, int slots);

}  // namespace diffloc
