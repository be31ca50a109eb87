#include "core/float_median.h"

#include <bit>
#include <cstdint>
#include <stdexcept>

namespace diffloc {

double MedianOfFloats(const std::vector<double>& values) {
  if (values.empty()) throw std::invalid_argument("MedianOfFloats: no values");
  std::vector<std::uint32_t> keys(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(static_cast<float>(values[i]));
    keys[i] = (bits & 0x80000000u) ? ~bits : (bits | 0x80000000u);
  }
  std::size_t rank = values.size() / 2, n = keys.size();
  for (int shift = 24; shift >= 0; shift -= 8) {  // one byte of the key per pass, highest first
    std::size_t count[256] = {};
    for (std::size_t i = 0; i < n; ++i) ++count[(keys[i] >> shift) & 0xFF];
    std::uint32_t digit = 0;
    while (rank >= count[digit]) rank -= count[digit++];
    std::size_t kept = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (((keys[i] >> shift) & 0xFF) == digit) keys[kept++] = keys[i];
    n = kept;
  }
  const std::uint32_t key = keys[0];
  return std::bit_cast<float>((key & 0x80000000u) ? (key & 0x7FFFFFFFu) : ~key);
}

}  // namespace diffloc
