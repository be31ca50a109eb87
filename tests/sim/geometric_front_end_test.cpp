// The geometric front end (DESIGN §6.1): audible paths in the array frame, the spread that
// follows wavelength over aperture, and spurious directions at their rate.
#include "sim/geometric_front_end.h"

#include <gtest/gtest.h>

#include <numbers>

#include "sim/source_signal.h"
#include "tests/sim/signal_test_util.h"
#include "tests/test_util.h"

namespace diffloc {
namespace {

using testing::DirectPath;

constexpr double kDeg = std::numbers::pi / 180;

TEST(GeometricFrontEnd, ReportsTheAudiblePathsInTheArrayFrame) {
  SignalClass clap;
  ASSERT_TRUE(FindSignalClass("clap", &clap));
  GeometricFrontEndOptions options;
  options.spread_fraction = 0;  // no angular error
  options.spurious_rate = 0;
  const GeometricFrontEnd fe(options, clap);
  const std::vector<PropagationPath> paths = {DirectPath(2.0 * Vec3(1, 0, 0)),
                                              DirectPath(6.0 * Vec3(0, 1, 0))};
  // The array is yawed by 90°: world +y is its +x.
  const Eigen::Quaterniond world_to_array(Eigen::AngleAxisd(-90 * kDeg, Vec3::UnitZ()));
  std::mt19937_64 rng(1);
  const auto dirs = fe.Hop(paths, true, world_to_array, rng);
  ASSERT_EQ(dirs.size(), 2u);
  bool saw_strong = false;
  for (const ObservedDirection& d : dirs) {
    if (d.energy == 1.0) {
      saw_strong = true;
      EXPECT_TRUE(d.direction.isApprox(Vec3(0, -1, 0), 1e-12));
    } else {
      EXPECT_TRUE(d.direction.isApprox(Vec3(1, 0, 0), 1e-12));
      EXPECT_GT(d.energy, 0.5);  // 9.5 dB weaker, SNR still high
      EXPECT_LT(d.energy, 1.0);
    }
  }
  EXPECT_TRUE(saw_strong);
  // Silent: nothing (no spurious ones either at rate 0).
  EXPECT_TRUE(fe.Hop(paths, false, world_to_array, rng).empty());
  // Below the noise: nothing.
  EXPECT_TRUE(fe.Hop({DirectPath(1e4 * Vec3(1, 0, 0))}, true, world_to_array, rng).empty());
}

TEST(GeometricFrontEnd, SpreadFollowsWavelengthOverAperture) {
  SignalClass clap;
  ASSERT_TRUE(FindSignalClass("clap", &clap));
  const GeometricFrontEndOptions options;
  const PropagationPath p = DirectPath(3.0 * Vec3(1, 0, 0));
  // Heard in every band up to 4 kHz: λ = (Σ λ_b⁻²)^−½ ≈ 0.0743 m, σ = 0.15 λ / 0.3 m ≈ 2.13°.
  const double clap_spread = GeometricFrontEnd(options, clap).PathSpreadRad(p);
  EXPECT_NEAR(clap_spread / kDeg, 2.13, 0.02);
  // The same path with everything above 500 Hz lost (a low-pass, as behind an obstacle): wider.
  PropagationPath low = p;
  for (int b = 4; b < kNumBands; ++b) low.gain[b] *= 1e-4;
  const double low_spread = GeometricFrontEnd(options, clap).PathSpreadRad(low);
  EXPECT_GT(low_spread, 3 * clap_spread);
  EXPECT_LE(low_spread, options.max_spread_deg * kDeg + 1e-12);
  // Measured spread of many reported directions matches σ (2D Gaussian: mean angle σ√(π/2)).
  GeometricFrontEndOptions quiet;
  quiet.spurious_rate = 0;
  const GeometricFrontEnd fe(quiet, clap);
  std::mt19937_64 rng(3);
  double sum = 0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const auto d = fe.Hop({p}, true, Eigen::Quaterniond::Identity(), rng);
    sum += std::acos(std::clamp(d[0].direction.x(), -1.0, 1.0));
  }
  EXPECT_NEAR(sum / n, clap_spread * std::sqrt(std::numbers::pi / 2), 0.05 * clap_spread);
}

TEST(GeometricFrontEnd, SpuriousDirectionsAppearAtTheirRate) {
  SignalClass clap;
  ASSERT_TRUE(FindSignalClass("clap", &clap));
  GeometricFrontEndOptions options;
  options.spurious_rate = 0.25;
  const GeometricFrontEnd fe(options, clap);
  std::mt19937_64 rng(9);
  int count = 0;
  for (int i = 0; i < 4000; ++i) {
    const auto d = fe.Hop({}, false, Eigen::Quaterniond::Identity(), rng);
    count += static_cast<int>(d.size());
    for (const auto& x : d) EXPECT_LE(x.energy, options.spurious_max_energy);
  }
  EXPECT_NEAR(count / 4000.0, 0.25, 0.03);
}

TEST(GeometricFrontEnd, DefaultOptionsAreValidAndMessagesNameTheKeyAndValue) {
  testing::ExpectValidDefaultsAndMessage<GeometricFrontEndOptions>(
      [](auto& o) { o.spurious_rate = 2; }, "spurious_rate = 2: must be in [0, 1]");
}

}  // namespace
}  // namespace diffloc
