// diffloc: reading ODAS sound-source-localization output (DESIGN §5.3).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/mesh.h"

namespace diffloc {

struct OdasReadOptions {
  double hop_s = 0.008;           // ODAS's hop: 128 samples at 16 kHz
  double energy_threshold = 0.3;  // entries with a lower E are dropped

  bool IsValid(std::string* error) const;
};

// One direction of arrival in the array's frame (unit vector) with ODAS's energy E ∈ [0, 1].
struct ArrayDirection {
  Vec3 direction = Vec3::UnitX();
  double energy = 0;
};

struct OdasHop {
  long long time_stamp = 0;                // hop index
  double time_s = 0;                       // time_stamp × hop_s
  std::vector<ArrayDirection> directions;  // after dropping weak entries and zero vectors
};

// Parses ODAS SSL JSON: objects {"timeStamp": N, "src": [{"x", "y", "z", "E"}, …]} one after the
// other, with or without newlines or commas between them (an enclosing JSON array is accepted
// too). Zero vectors (ODAS's empty slots) and entries with E below the threshold are dropped;
// other vectors are normalised. Throws InputError naming `origin` and the line for malformed or
// truncated JSON, a missing or non-numeric field, NaN or infinite numbers, E outside [0, 1], or
// a time stamp that goes backwards.
std::vector<OdasHop> ParseOdasSsl(const std::string& text, const std::string& origin,
                                  const OdasReadOptions& options = {});
std::vector<OdasHop> ReadOdasSsl(const std::filesystem::path& path,
                                 const OdasReadOptions& options = {});

}  // namespace diffloc
