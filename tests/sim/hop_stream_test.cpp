// HopStream: the hop-by-hop front ends fed in blocks of any size hear what HearAudio hears.
#include "sim/hop_stream.h"

#include <gtest/gtest.h>

#include <random>

#include "core/error.h"
#include "sim/odas_writer.h"

namespace diffloc {
namespace {

// 1.5 s of an 8-microphone cube hearing two bursts from a direction, in sensor noise.
Channels Recording(const MicArray& array, double fs) {
  const std::size_t n = static_cast<std::size_t>(1.5 * fs);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0.0, 1.0);
  Channels x(array.size(), std::vector<double>(n));
  for (auto& c : x)
    for (double& v : c) v = 0.002 * g(rng);
  const Vec3 from = Vec3(0.3, -0.8, 0.4).normalized();
  for (const double t0 : {0.3, 0.9}) {
    std::vector<double> burst(800);
    for (double& v : burst) v = 0.3 * g(rng);
    for (int m = 0; m < array.size(); ++m) {
      const long long start =
          std::llround(t0 * fs - array.positions[m].dot(from) / kDefaultSpeedOfSound * fs);
      for (std::size_t i = 0; i < burst.size(); ++i) x[m][start + i] += burst[i];
    }
  }
  return x;
}

TEST(HopStream, BlocksOfAnySizeHearWhatTheWholeRecordingHears) {
  FrontEndContext context;
  const Channels audio = Recording(context.array, context.sample_rate_hz);
  const std::size_t n = audio.front().size();
  std::vector<double> interleaved(n * audio.size());
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t c = 0; c < audio.size(); ++c) interleaved[i * audio.size() + c] = audio[c][i];
  for (const char* kind : {"srp-phat", "gcc-phat"}) {
    const long long hops = static_cast<long long>(n) / context.srp.hop;
    const std::string whole =
        WriteOdasSsl(MakeFrontEnd(kind, context)->HearAudio(audio, hops).hops, 4);
    ASSERT_GT(whole.size(), 1000u);
    for (const std::size_t block : {std::size_t{1}, std::size_t{128}, std::size_t{16000}}) {
      std::vector<OdasFrame> heard;
      HopStream stream(kind, context, [&](const OdasFrame& f) { heard.push_back(f); });
      for (std::size_t at = 0; at < n; at += block)
        stream.Feed(interleaved.data() + at * audio.size(), std::min(block, n - at));
      EXPECT_EQ(stream.hops(), hops) << kind << ", blocks of " << block;
      EXPECT_TRUE(WriteOdasSsl(heard, 4) == whole) << kind << ", blocks of " << block;
    }
  }
  EXPECT_THROW(HopStream("onset", context, [](const OdasFrame&) {}), InputError);
}

}  // namespace
}  // namespace diffloc
