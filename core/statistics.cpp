#include "core/statistics.h"
#include "core/string_format.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace diffloc {

Spread SpreadOf(std::vector<double> values) {
  values.erase(
      std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
      values.end());
  Spread s;
  s.n = static_cast<int>(values.size());
  if (values.empty()) {
    s.median = s.q25 = s.q75 = std::numeric_limits<double>::quiet_NaN();
    return s;
  }
  std::sort(values.begin(), values.end());
  auto quantile = [&](double p) {
    const double h = (values.size() - 1) * p;
    const std::size_t lo = static_cast<std::size_t>(std::floor(h));
    const std::size_t hi = std::min(lo + 1, values.size() - 1);
    return values[lo] + (h - lo) * (values[hi] - values[lo]);
  };
  s.median = quantile(0.5);
  s.q25 = quantile(0.25);
  s.q75 = quantile(0.75);
  return s;
}

std::string FormatNumber(double v, const char* format) {
  if (!std::isfinite(v)) return "–";
  std::string buf = StringPrintf(format, v);
  return buf;
}

std::string FormatSpread(const Spread& spread, const char* format) {
  if (spread.n == 0) return "–";
  if (spread.n == 1) return FormatNumber(spread.median, format);
  return FormatNumber(spread.median, format) + " [" + FormatNumber(spread.q25, format) + ", " +
         FormatNumber(spread.q75, format) + "]";
}

}  // namespace diffloc
