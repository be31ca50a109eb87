// diffloc: what both front ends share (DESIGN §6.4): ODAS's hop, how many directions a hop
// reports, and the room's background noise level.
#pragma once

#include <string>

namespace diffloc {

struct FrontEndCommon {
  double hop_s = 0.008;    // ODAS: 128 samples at 16 kHz
  int max_directions = 4;  // ODAS tracks up to 4 potential sources per hop
  // Background noise of a quiet lab or office with ventilation (about NC-30), dB SPL: the
  // geometric front end's audibility floor, the signal-level front end's sensor noise.
  double noise_level_db = 35.0;

  // Names the key (as in a scenario's frontend map) and its value when one is out of range.
  bool IsValid(std::string* error) const;
};

}  // namespace diffloc
