#include "sim/mic_array.h"

#include <cmath>

#include "core/error.h"

namespace diffloc {

MicArray MicArray::Cube(double side_m) {
  MicArray a;
  const double h = 0.5 * side_m;
  for (int i = 0; i < 8; ++i)
    a.positions.emplace_back((i & 1) ? h : -h, (i & 2) ? h : -h, (i & 4) ? h : -h);
  return a;
}

double MicArray::Aperture() const {
  double d = 0;
  for (const Vec3& p : positions)
    for (const Vec3& q : positions) d = std::max(d, (p - q).norm());
  return d;
}

bool MicArray::IsValid(std::string* error) const {
  if (positions.size() < 2) return InvalidBecause(error, "an array needs at least 2 microphones");
  for (std::size_t i = 0; i < positions.size(); ++i)
    if (!positions[i].allFinite())
      return InvalidBecause(error, "microphones[" + std::to_string(i) + "]: must be finite");
  for (std::size_t i = 0; i < positions.size(); ++i)
    for (std::size_t j = i + 1; j < positions.size(); ++j)
      if ((positions[i] - positions[j]).norm() < 0.01)
        return InvalidBecause(error, "microphones[" + std::to_string(i) + "] and [" +
                                         std::to_string(j) + "] are closer than 1 cm");
  return true;
}

}  // namespace diffloc
