// Known answers of the beam arrival timer: the leading edges of a weak arrival and of a 16 dB
// stronger one 4 ms later are 4 ms apart, and nothing coherent comes from where no sound does.
#include "sim/beam_arrival_timer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <optional>

#include "tests/sim/signal_test_util.h"

namespace diffloc {
namespace {

using testing::kFs;
using testing::MakeTwoArrivals;
using testing::TwoArrivals;

constexpr long long kDelay = 64;  // 4 ms at 16 kHz, MakeTwoArrivals' delay of B after A

TEST(BeamArrivalTimer, LeadingEdgesOfAWeakAndAStrongArrivalAreTheirDelayApart) {
  for (std::uint64_t seed : {1, 2, 3, 4, 5}) {
    SCOPED_TRACE(seed);
    const TwoArrivals t = MakeTwoArrivals(seed);
    const long long onset = static_cast<long long>(t.onset);
    BeamArrivalTimer timer(t.array, kFs, 300, 7000, 343.0, 1.0);
    timer.Load(t.channels, onset - 160, onset + 800);
    const std::optional<long long> a = timer.LeadingEdge(t.a, onset - 64, onset + 48);
    const std::optional<long long> b =
        timer.LeadingEdge(t.b, onset + kDelay - 48, onset + kDelay + 48);
    ASSERT_TRUE(a && b);
    // Within the clap's 1 ms ramp of its start, and the delay to a quarter of a millisecond.
    EXPECT_GE(*a, onset - 4);
    EXPECT_LE(*a, onset + 16);
    EXPECT_NEAR(static_cast<double>(*b - *a), kDelay, 4.0);
  }
}

TEST(BeamArrivalTimer, PowerIsCoherentOnlyTowardsTheArrival) {
  const TwoArrivals t = MakeTwoArrivals(1);
  const long long onset = static_cast<long long>(t.onset);
  BeamArrivalTimer timer(t.array, kFs, 300, 7000, 343.0, 1.0);
  const long long begin = onset - 160;
  timer.Load(t.channels, begin, onset + 800);
  auto peak = [&](const Vec3& u, long long from, long long to) {
    const std::vector<double> p = timer.Power(u);
    return *std::max_element(p.begin() + (from - begin), p.begin() + (to - begin));
  };
  // A alone (before B): towards A, far above the noise before it and above what reaches the
  // opposite direction.
  const double at_a = peak(t.a, onset, onset + kDelay);
  EXPECT_GT(at_a, 100 * peak(t.a, begin, onset - 32));
  EXPECT_GT(at_a, 10 * peak(-t.a, onset, onset + kDelay));
  // A range too short for a step has no edge.
  EXPECT_FALSE(timer.LeadingEdge(t.a, onset, onset + 7));
}

}  // namespace
}  // namespace diffloc
