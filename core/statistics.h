// diffloc: the spread of a result over seeds (one seed is one draw).
#pragma once

#include <string>
#include <vector>

namespace diffloc {

// Median and interquartile range of the finite values (linear interpolation between order
// statistics, Hyndman & Fan's type 7, as numpy and R default to); NaN when there are none.
struct Spread {
  double median = 0, q25 = 0, q75 = 0;
  int n = 0;  // finite values
};
Spread SpreadOf(std::vector<double> values);

// "0.33 [0.25, 0.41]" (median [q25, q75]), "0.33" for a single value, "–" for none.
std::string FormatSpread(const Spread& spread, const char* format = "%.2f");

// `format` applied to v, or "–" when v is not finite.
std::string FormatNumber(double v, const char* format = "%.2f");

}  // namespace diffloc
