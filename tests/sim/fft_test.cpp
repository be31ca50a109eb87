// Real FFTs (sim/fft.cpp): the transform's known answers, the 1/n-scaled inverse, and even lengths
// that are not powers of two.
#include "sim/fft.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

namespace diffloc {
namespace {

TEST(Fft, ImpulseIsFlatAndACosineIsTwoHalfBins) {
  RealFft fft(16);
  EXPECT_EQ(fft.bins(), 9);
  std::vector<std::complex<double>> X;
  fft.Forward({1.0}, &X);  // one sample, zero-padded to 16
  ASSERT_EQ(X.size(), 9u);
  for (const auto& x : X) EXPECT_NEAR(std::abs(x - 1.0), 0.0, 1e-12);
  std::vector<double> c(16);
  for (int t = 0; t < 16; ++t) c[t] = std::cos(2 * std::numbers::pi * 3 * t / 16);
  fft.Forward(c, &X);
  for (int k = 0; k < 9; ++k) EXPECT_NEAR(std::abs(X[k]), k == 3 ? 8.0 : 0.0, 1e-9) << k;
  // A delay by d samples is the phase e^{−2πikd/n}.
  std::vector<double> delayed(16, 0.0);
  delayed[5] = 1;
  fft.Forward(delayed, &X);
  EXPECT_NEAR(std::abs(X[2] - std::polar(1.0, -2 * std::numbers::pi * 2 * 5 / 16)), 0.0, 1e-12);
}

TEST(Fft, InverseUndoesForwardAtAnyLength) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g;
  for (const int n : {30, 64, 1000}) {  // 30 = 2 · 3 · 5: not a power of two
    RealFft fft(n);
    std::vector<double> x(n), y;
    for (double& v : x) v = g(rng);
    std::vector<std::complex<double>> X;
    fft.Forward(x, &X);
    fft.Inverse(X, &y);
    ASSERT_EQ(y.size(), x.size());
    for (int t = 0; t < n; ++t) EXPECT_NEAR(y[t], x[t], 1e-12) << n;
  }
  EXPECT_THROW(RealFft(15), std::invalid_argument);
  EXPECT_EQ(RealFft::NextPowerOfTwo(1), 1);
  EXPECT_EQ(RealFft::NextPowerOfTwo(513), 1024);
  EXPECT_EQ(RealFft::NextPowerOfTwo(1024), 1024);
}

TEST(ApplyLinearPhase, IsTheProductWithEveryBinsOwnPhase) {
  // Against e^{−jθk} from std::polar bin by bin, over counts that end inside and on a block.
  for (const int count : {1, 31, 32, 33, 513, 1025})
    for (const double theta : {0.0, 0.001, 1.0, -2.5, 3.14159}) {
      std::vector<std::complex<double>> in(count), out(count);
      for (int k = 0; k < count; ++k) in[k] = {std::cos(0.3 * k) + 2.0, std::sin(0.7 * k)};
      ApplyLinearPhase(in.data(), theta, &out);
      // Relative to |in[k]|, against phases from θ·k in long double (the reference's own rounding
      // of θ·k, up to 3·10³ rad here, would be ~10⁻¹³ in double).
      double worst = 0;
      for (int k = 0; k < count; ++k) {
        const std::complex<long double> phase =
            std::polar(1.0L, -static_cast<long double>(theta) * k);
        const std::complex<double> expected =
            in[k] * std::complex<double>(static_cast<double>(phase.real()),
                                         static_cast<double>(phase.imag()));
        worst = std::max(worst, std::abs(out[k] - expected) / std::abs(in[k]));
      }
      EXPECT_LT(worst, 1e-12) << count << " " << theta;
    }
}

TEST(ApplyLinearPhase, AWholeSampleDelayShiftsTheSignal) {
  const int n = 64, delay = 5;
  RealFft fft(n);
  std::vector<double> x(n, 0.0), y;
  x[10] = 1.0;
  x[11] = -0.5;
  std::vector<std::complex<double>> X, Y(fft.bins());
  fft.Forward(x, &X);
  ApplyLinearPhase(X.data(), 2 * std::numbers::pi * delay / n, &Y);
  fft.Inverse(Y, &y);
  for (int t = 0; t < n; ++t) EXPECT_NEAR(y[t], x[(t - delay + n) % n], 1e-12) << t;
}

}  // namespace
}  // namespace diffloc
