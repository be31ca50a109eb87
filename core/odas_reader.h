// diffloc: reading ODAS sound-source-localization output (DESIGN §5.3).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/mesh.h"

namespace diffloc {

struct OdasReadOptions {
  double hop_s = 0.008;           // ODAS's hop: 128 samples at 16 kHz
  double energy_threshold = 0.3;  // entries with a lower E are dropped
  // Entries that carry `delay_ms` (onset arrivals, DESIGN §6.5) were already kept by the onset
  // front end's own threshold, relative to its short frames' noise floor, where E is far below an
  // ordinary frame's; they are dropped below this one instead.
  double onset_energy_threshold = 0.0;

  bool IsValid(std::string* error) const;
};

// One direction of arrival in the array's frame (unit vector) with ODAS's energy E ∈ [0, 1] and,
// for an onset's arrivals (DESIGN §6.5), its time after the first arrival of the same burst, and
// the front end's angular spread of it (a standard deviation, degrees; DESIGN §6.6), when the
// front end reports one (ODAS does not). Both the readers and the simulator's front ends use
// this type.
struct ArrayDirection {
  ArrayDirection() = default;
  ArrayDirection(const Vec3& direction_, double energy_,
                 std::optional<double> delay_ms_ = std::nullopt)
      : direction(direction_), energy(energy_), delay_ms(delay_ms_) {}

  Vec3 direction = Vec3::UnitX();
  double energy = 0;
  std::optional<double> delay_ms;    // ms after the burst's first arrival; none for ODAS output
  std::optional<double> spread_deg;  // σ of the direction, degrees, in (0, 90]; none for ODAS
};

// One JSON object. The directions in it that carry a delay form one burst: their delays are
// comparable with each other and with no other object's.
struct OdasHop {
  long long time_stamp = 0;                // hop index
  double time_s = 0;                       // time_stamp × hop_s
  std::vector<ArrayDirection> directions;  // after dropping weak entries and zero vectors
};

// Parses ODAS SSL JSON: objects {"timeStamp": N, "src": [{"x", "y", "z", "E"}, …]} one after the
// other, with or without newlines or commas between them (an enclosing JSON array is accepted
// too). `src` may hold any number of entries and each may carry "delay_ms" (finite, in
// [0, 1000]); time stamps may repeat (an onset's object shares its hop). Zero vectors (ODAS's empty
// slots) and entries with E below the threshold are dropped; other vectors are normalised. Throws
// InputError naming `origin` and the line for malformed or truncated JSON, a missing or non-numeric
// field, NaN or infinite numbers, E outside [0, 1], or a time stamp that goes backwards.
std::vector<OdasHop> ParseOdasSsl(const std::string& text, const std::string& origin,
                                  const OdasReadOptions& options = {});
std::vector<OdasHop> ReadOdasSsl(const std::filesystem::path& path,
                                 const OdasReadOptions& options = {});

}  // namespace diffloc
