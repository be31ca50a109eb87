// GCC-PHAT (sim/gcc_phat.h): a plane wave's direction from the pairs' delays, a wide spread for
// incoherent noise, and the front-end table's gcc-phat row.
#include "sim/gcc_phat.h"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "core/error.h"
#include "sim/front_end.h"
#include "tests/sim/signal_test_util.h"

namespace diffloc {
namespace {

using testing::AngleDeg;
using testing::kFs;

std::vector<double> WhiteNoise(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> x(n);
  for (double& v : x) v = g(rng);
  return x;
}

// Known answer: broadband noise arriving as one plane wave; every pair's delay is then the
// plane wave's (p_j − p_i)·u / c, and the least-squares fit recovers u.
TEST(GccPhat, APlaneWaveOfNoiseGivesItsDirectionWithinTwoDegrees) {
  const MicArray array = MicArray::Cube(0.3);
  GccPhat gcc(array, kFs, SrpPhatOptions{});
  int k = 0;
  for (const double elevation : {-40.0, 0.0, 35.0, 70.0})
    for (const double azimuth : {10.0, 100.0, 215.0}) {
      const double el = elevation * std::numbers::pi / 180, az = azimuth * std::numbers::pi / 180;
      const Vec3 u(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
      Channels channels(array.size(), std::vector<double>(3000, 0.0));
      testing::AddPlaneWave(WhiteNoise(2400, ++k), u, 300, 1.0, array, &channels);
      const std::vector<ObservedDirection> d = gcc.FrameEndingAt(channels, 2200);
      ASSERT_EQ(d.size(), 1u);
      SCOPED_TRACE(::testing::Message() << "azimuth " << azimuth << " elevation " << elevation);
      EXPECT_LT(AngleDeg(d.front().direction, u), 2.0);
      EXPECT_GT(d.front().energy, 0.8);
      ASSERT_TRUE(d.front().spread_deg);
      EXPECT_LT(*d.front().spread_deg, 3.0);
    }
}

// Independent noise at every microphone has no common delay: the pairs' peaks are anywhere and
// the fit's spread says so.
TEST(GccPhat, IncoherentNoiseGivesAWideSpreadAndLowEnergy) {
  const MicArray array = MicArray::Cube(0.3);
  GccPhat gcc(array, kFs, SrpPhatOptions{});
  Channels channels;
  for (int m = 0; m < array.size(); ++m) channels.push_back(WhiteNoise(3000, 100 + m));
  const std::vector<ObservedDirection> d = gcc.FrameEndingAt(channels, 2200);
  ASSERT_EQ(d.size(), 1u);
  ASSERT_TRUE(d.front().spread_deg);
  EXPECT_GT(*d.front().spread_deg, 10.0);
  EXPECT_LT(d.front().energy, 0.4);
}

TEST(GccPhat, AFlatArrayIsRefusedByName) {
  MicArray flat;
  flat.positions = {Vec3(0, 0, 0), Vec3(0.2, 0, 0), Vec3(0, 0.2, 0), Vec3(0.2, 0.2, 0)};
  try {
    GccPhat gcc(flat, kFs, SrpPhatOptions{});
    FAIL() << "a flat array was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("in a plane"), std::string::npos) << e.what();
  }
}

// The table's row: built by name, it hears audio and reports one direction per hop, the class's.
TEST(GccPhat, TheFrontEndTableBuildsItByName) {
  FrontEndContext context;
  const std::unique_ptr<FrontEnd> front_end = MakeFrontEnd("gcc-phat", context);
  ASSERT_EQ(front_end->input(), FrontEndInput::kAudio);
  Channels channels(context.array.size(), std::vector<double>(4096, 0.0));
  const Vec3 u = Vec3(0.3, -0.8, 0.4).normalized();
  testing::AddPlaneWave(WhiteNoise(4000, 7), u, 50, 1.0, context.array, &channels);
  const Observations o = front_end->HearAudio(channels, 30);
  ASSERT_EQ(o.hops.size(), 30u);
  EXPECT_TRUE(o.onsets.empty());
  GccPhat gcc(context.array, context.sample_rate_hz, context.srp);
  for (long long h = 5; h < 30; ++h) {
    ASSERT_EQ(o.hops[h].sources.size(), 1u) << h;
    EXPECT_EQ(o.hops[h].sources.front().direction, gcc.Hop(channels, h).front().direction);
    EXPECT_LT(AngleDeg(o.hops[h].sources.front().direction, u), 2.0) << h;
  }
  EXPECT_THROW(MakeFrontEnd("music", context), InputError);
}

}  // namespace
}  // namespace diffloc
