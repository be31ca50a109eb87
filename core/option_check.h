// diffloc: range checks for options structs whose messages name the option as it is written in a
// parameter file and its value, e.g. "theta_merge_deg = 120: must be in [0, 90)" (the style of
// Ceres' Solver::Options::IsValid). Each check stores its message and returns false on failure.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.h"
#include "core/string_format.h"

namespace diffloc {

class OptionCheck {
 public:
  explicit OptionCheck(std::string* error) : error_(error) {}

  // v in the interval from lo to hi, each end closed unless said open; NaN and ±∞ fail.
  bool InRange(const char* key, double v, double lo, double hi, bool lo_open = false,
               bool hi_open = false) const {
    const bool ok =
        std::isfinite(v) && (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
    return ok || Fail(key, v,
                      std::string("must be in ") + (lo_open ? "(" : "[") + Number(lo) + ", " +
                          Number(hi) + (hi_open ? ")" : "]"));
  }
  bool Finite(const char* key, double v) const {
    return std::isfinite(v) || Fail(key, v, "must be a finite number");
  }
  bool Positive(const char* key, double v) const {
    return (std::isfinite(v) && v > 0) || Fail(key, v, "must be positive");
  }
  bool NonNegative(const char* key, double v) const {
    return (std::isfinite(v) && v >= 0) || Fail(key, v, "must be non-negative");
  }
  bool AtLeast(const char* key, double v, double lo) const {
    return (std::isfinite(v) && v >= lo) || Fail(key, v, "must be at least " + Number(lo));
  }
  // A power of two in [lo, hi] (FFT and frame sizes).
  bool PowerOfTwo(const char* key, int v, int lo, int hi) const {
    return (v >= lo && v <= hi && (v & (v - 1)) == 0) ||
           Fail(key, v, "must be a power of two in [" + Number(lo) + ", " + Number(hi) + "]");
  }
  // A frequency band: min_frequency_hz ≥ 0 and max_frequency_hz above it (named as written).
  bool Band(double min_frequency_hz, double max_frequency_hz) const {
    return NonNegative("min_frequency_hz", min_frequency_hz) &&
           That(max_frequency_hz > min_frequency_hz, "max_frequency_hz", max_frequency_hz,
                "must exceed min_frequency_hz");
  }
  // Any other condition, with its own wording ("must be a power of two in [64, 8192]").
  bool That(bool ok, const char* key, double v, const std::string& what) const {
    return ok || Fail(key, v, what);
  }

 private:
  static std::string Number(double v) {
    std::string s = StringPrintf("%g", v);
    return s;
  }
  bool Fail(const char* key, double v, const std::string& what) const {
    return InvalidBecause(error_, std::string(key) + " = " + Number(v) + ": " + what);
  }
  std::string* error_;
};

}  // namespace diffloc
