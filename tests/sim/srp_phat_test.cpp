// SRP-PHAT (DESIGN §6.4): in free field the strongest direction is within three degrees.
#include "sim/srp_phat.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "sim/array_signal.h"
#include "sim/impulse_response.h"
#include "sim/mic_array.h"
#include "sim/source_signal.h"
#include "sim/source_waveform.h"
#include "tests/sim/signal_test_util.h"

namespace diffloc {
namespace {

using testing::AngleDeg;
using testing::DirectPath;
using testing::kFs;

// Free field, one source, no noise: the strongest direction of every active hop.
TEST(SrpPhat, FreeFieldStrongestDirectionWithinThreeDegrees) {
  const MicArray array = MicArray::Cube(0.3);
  SrpPhat srp(array, kFs, {});
  SignalClass clap;
  ASSERT_TRUE(FindSignalClass("clap", &clap));
  const double duration = 2.0;
  const Activity activity(SignalKind::kClap, duration, ActivityOptions{}, 1);
  const std::vector<double> x = ClapWaveform(activity, clap, duration, kFs, 3);
  std::vector<double> errors;
  for (double elevation : {-30.0, 0.0, 20.0, 50.0})
    for (double azimuth : {0.0, 37.0, 90.0, 155.0, 230.0, 300.0}) {
      const double el = elevation * std::numbers::pi / 180, az = azimuth * std::numbers::pi / 180;
      const Vec3 u(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
      const PropagationPath path = DirectPath(3.0 * u);
      auto ir = std::make_shared<ArrayImpulseResponse>(
          PathImpulseResponses({path}, array, Eigen::Quaterniond::Identity(), {}));
      const Channels ch =
          RenderArraySignals(x, kFs, array.size(), 0.05, [&](double) { return ir; });
      int hops = 0, good = 0;
      for (long long h = 0; (h + 1) * 128 <= static_cast<long long>(x.size()); ++h) {
        // Active: the frame's last hop holds sound that left the source during a burst.
        const double t = ((h + 1) * 128 - 64) / kFs - path.delay_s;
        if (!activity.Active(t)) continue;
        const auto found = srp.Hop(ch, h);
        const double e = AngleDeg(found.front().direction, u);
        errors.push_back(e);
        ++hops;
        good += e <= 3.0;
      }
      ASSERT_GT(hops, 10);
      EXPECT_GE(good, 0.95 * hops) << "azimuth " << azimuth << " elevation " << elevation;
    }
  std::sort(errors.begin(), errors.end());
  RecordProperty("median_error_deg", std::to_string(errors[errors.size() / 2]));
  RecordProperty("p95_error_deg", std::to_string(errors[errors.size() * 95 / 100]));
  std::printf(
      "free-field SRP-PHAT, 8-mic 0.3 m cube: median %.2f°, 95th %.2f°, max %.2f° over %zu hops\n",
      errors[errors.size() / 2], errors[errors.size() * 95 / 100], errors.back(), errors.size());
}

TEST(SrpPhat, DefaultOptionsAreValidAndMessagesNameTheKeyAndValue) {
  std::string why;
  EXPECT_TRUE(SrpPhatOptions{}.IsValid(&why)) << why;
  SrpPhatOptions srp;
  srp.frame = 500;
  EXPECT_FALSE(srp.IsValid(&why));
  EXPECT_EQ(why, "frame = 500: must be a power of two in [64, 8192]");
}

}  // namespace
}  // namespace diffloc
