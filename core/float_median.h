// diffloc: the exact median of many floats, in linear time (SRP-PHAT's baseline per frame).
#pragma once

#include <vector>

namespace diffloc {

// The element of rank n / 2 (0-based, ascending) of `values`, n > 0 finite numbers that are
// floats held as doubles (a scan's float sums): the value std::nth_element would put there. A
// radix select on the floats' bits read as unsigned keys in the numbers' order (−0 and +0 differ
// as keys; either is the same median for arithmetic). Throws std::invalid_argument when empty.
double MedianOfFloats(const std::vector<double>& values);

}  // namespace diffloc
