#include "core/float_median.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <stdexcept>

namespace diffloc {

double MedianOfFloats(const std::vector<double>& values) {
  if (values.empty()) throw std::invalid_argument("MedianOfFloats: no values");
  if (values.size() > UINT32_MAX) throw std::invalid_argument("MedianOfFloats: too many values");
  std::vector<std::uint32_t> keys(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(static_cast<float>(values[i]));
    keys[i] = (bits & 0x80000000u) ? ~bits : (bits | 0x80000000u);
  }
  std::size_t rank = values.size() / 2, n = keys.size();
  // Three passes over the surviving keys, on bits 31–21 (sign, exponent, two bits of mantissa),
  // 20–10 and 9–0: the first already separates values that differ by a few per cent.
  constexpr int kShift[3] = {21, 10, 0}, kBits[3] = {11, 11, 10};
  std::vector<std::uint32_t> count(std::size_t{1} << 11);
  for (int pass = 0; pass < 3; ++pass) {
    const int shift = kShift[pass];
    const std::uint32_t mask = (std::uint32_t{1} << kBits[pass]) - 1;
    std::fill(count.begin(), count.begin() + mask + 1, 0);
    for (std::size_t i = 0; i < n; ++i) ++count[(keys[i] >> shift) & mask];
    std::uint32_t digit = 0;
    while (rank >= count[digit]) rank -= count[digit++];
    std::size_t kept = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (((keys[i] >> shift) & mask) == digit) keys[kept++] = keys[i];
    n = kept;
  }
  const std::uint32_t key = keys[0];
  return std::bit_cast<float>((key & 0x80000000u) ? (key & 0x7FFFFFFFu) : ~key);
}

}  // namespace diffloc
