#include "sim/geometric_front_end.h"

#include <gtest/gtest.h>

#include <numbers>

#include "sim/source_signal.h"
#include "sim/track.h"

namespace diffloc {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

PropagationPath FreeFieldPath(const Vec3& dir, double length) {
  PropagationPath p;
  p.kind = "direct";
  p.arrival_dir = dir.normalized();
  p.length_m = length;
  for (int b = 0; b < kNumBands; ++b)
    p.gain[b] = std::polar(1.0 / length, -Wavenumber(b, kDefaultSpeedOfSound) * length);
  return p;
}

TEST(GeometricFrontEnd, ReportsTheAudiblePathsInTheArrayFrame) {
  SignalClass clap;
  ASSERT_TRUE(FindSignalClass("clap", &clap));
  GeometricFrontEndOptions options;
  options.spread_fraction = 0;  // no angular error
  options.spurious_rate = 0;
  const GeometricFrontEnd fe(options, clap);
  const std::vector<PropagationPath> paths = {FreeFieldPath(Vec3(1, 0, 0), 2.0),
                                              FreeFieldPath(Vec3(0, 1, 0), 6.0)};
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
  EXPECT_TRUE(fe.Hop({FreeFieldPath(Vec3(1, 0, 0), 1e4)}, true, world_to_array, rng).empty());
}

TEST(GeometricFrontEnd, SpreadFollowsWavelengthOverAperture) {
  SignalClass clap;
  ASSERT_TRUE(FindSignalClass("clap", &clap));
  const GeometricFrontEndOptions options;
  const PropagationPath p = FreeFieldPath(Vec3(1, 0, 0), 3.0);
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

TEST(Track, WalksWaypointsAtItsSpeed) {
  Track t;
  t.waypoints = {Vec3(0, 0, 1), Vec3(3, 0, 1), Vec3(3, 4, 1)};
  t.speed_mps = 0.5;
  EXPECT_NEAR(t.Length(), 7.0, 1e-12);
  EXPECT_NEAR(t.Duration(), 14.0, 1e-12);
  EXPECT_TRUE(t.At(2.0).isApprox(Vec3(1, 0, 1)));
  EXPECT_TRUE(t.At(8.0).isApprox(Vec3(3, 1, 1)));
  EXPECT_TRUE(t.At(100.0).isApprox(Vec3(3, 4, 1)));
  EXPECT_TRUE(t.Heading(8.0).isApprox(Vec3(0, 1, 0)));
  std::string why;
  t.speed_mps = 0;
  EXPECT_FALSE(t.IsValid(&why));
}

TEST(Activity, ClapsAndSpeech) {
  const ActivityOptions options;
  const Activity claps(SignalKind::kClap, 30.0, options, 1);
  EXPECT_EQ(claps.intervals().size(), 30u);
  EXPECT_TRUE(claps.Active(0.52));
  EXPECT_FALSE(claps.Active(0.7));
  const Activity speech(SignalKind::kSpeechMale, 30.0, options, 4);
  const Activity same(SignalKind::kSpeechMale, 30.0, options, 4);
  const Activity other(SignalKind::kSpeechMale, 30.0, options, 5);
  EXPECT_EQ(speech.intervals(), same.intervals());
  EXPECT_NE(speech.intervals(), other.intervals());
  double talking = 0;
  for (const auto& [a, b] : speech.intervals()) {
    EXPECT_GE(b - a, 0.0);
    talking += b - a;
  }
  EXPECT_GT(talking / 30.0, 0.6);  // talk 1–3 s, pause 0.3–1 s: ~75 % of the time
  EXPECT_LT(talking / 30.0, 0.9);
}

}  // namespace
}  // namespace diffloc
