// TumStreamParser and Trajectory::Append: every whole pose line used however the bytes arrive;
// faults skipped with their line and byte offset; a streamed trajectory interpolates as a file's.
#include "core/tum_stream.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/error.h"

namespace diffloc {
namespace {

std::string Line(double t, double x) {
  return std::to_string(t) + " " + std::to_string(x) + " 2 3 0 0 0 1\n";
}

struct Heard {
  std::vector<TimedPose> poses;
  std::vector<std::string> warnings;
  TumStreamParser parser{"poses", [this](const TimedPose& p) { poses.push_back(p); },
                         [this](const std::string& w) { warnings.push_back(w); }};
};

TEST(TumStream, EveryWholeLineWhateverTheChunksTheBytesArriveIn) {
  std::string text = "# timestamp tx ty tz qx qy qz qw\n";
  for (int i = 0; i < 20; ++i) text += Line(0.1 * i, i);
  text.pop_back();  // the last line has no '\n': End parses it
  for (const std::size_t chunk : {std::size_t{1}, std::size_t{5}, std::size_t{64}, text.size()}) {
    Heard h;
    for (std::size_t at = 0; at < text.size(); at += chunk)
      h.parser.Feed(std::string_view(text).substr(at, chunk));
    EXPECT_EQ(h.poses.size(), 19u) << "before End, chunks of " << chunk;
    h.parser.End();
    ASSERT_EQ(h.poses.size(), 20u) << "chunks of " << chunk;
    for (int i = 0; i < 20; ++i) EXPECT_DOUBLE_EQ(h.poses[i].pose.position.x(), i);
    EXPECT_TRUE(h.warnings.empty());
    EXPECT_EQ(h.parser.bytes(), text.size());
  }
}

TEST(TumStream, MalformedBackwardsAndOverlongLinesAreSkippedWithTheirOffsets) {
  const std::string good0 = Line(0.0, 0), bad = "0.1 1 2 3 0 0 0\n", good1 = Line(0.2, 2),
                    backwards = Line(0.15, 9), zero = "0.3 1 2 3 0 0 0 0\n",
                    overlong = "0.4 " + std::string(TumStreamParser::kMaxLine, '7') + "\n",
                    good2 = Line(0.5, 5);
  Heard h;
  h.parser.Feed(good0 + bad + good1 + backwards + zero + overlong + good2);
  h.parser.End();
  ASSERT_EQ(h.poses.size(), 3u);
  EXPECT_DOUBLE_EQ(h.poses[2].pose.position.x(), 5.0);
  ASSERT_EQ(h.warnings.size(), 4u);
  const std::size_t at_bad = good0.size(), at_backwards = at_bad + bad.size() + good1.size(),
                    at_zero = at_backwards + backwards.size(), at_long = at_zero + zero.size();
  EXPECT_NE(h.warnings[0].find("line 2 (byte " + std::to_string(at_bad) + "): expected 8 numbers"),
            std::string::npos)
      << h.warnings[0];
  EXPECT_NE(h.warnings[1].find("line 4 (byte " + std::to_string(at_backwards) +
                               "): timestamp 0.15 does not increase"),
            std::string::npos)
      << h.warnings[1];
  EXPECT_NE(h.warnings[2].find("line 5 (byte " + std::to_string(at_zero) + "): zero quaternion"),
            std::string::npos)
      << h.warnings[2];
  EXPECT_NE(h.warnings[3].find("line 6 (byte " + std::to_string(at_long) + "): longer than"),
            std::string::npos)
      << h.warnings[3];
  EXPECT_EQ(h.parser.poses_used(), 3);
  EXPECT_EQ(h.parser.lines_skipped(), 4);
}

TEST(TumStream, AnAppendedTrajectoryInterpolatesAsOneReadWhole) {
  std::vector<TimedPose> all;
  for (int i = 0; i < 5; ++i)
    all.push_back(
        {0.5 * i,
         {Vec3(i, 2.0 * i, 1), Eigen::Quaterniond(Eigen::AngleAxisd(0.3 * i, Vec3::UnitZ()))}});
  const Trajectory whole(all);
  Trajectory streamed({all[0]});
  EXPECT_TRUE(streamed.IsFixed());  // one pose: fixed until the next arrives
  for (int i = 1; i < 5; ++i) streamed.Append(all[i]);
  EXPECT_FALSE(streamed.IsFixed());
  for (double t = 0; t <= 2.0; t += 0.13) {
    EXPECT_TRUE(streamed.At(t).position.isApprox(whole.At(t).position, 1e-12)) << t;
    EXPECT_TRUE(streamed.At(t).orientation.isApprox(whole.At(t).orientation, 1e-12)) << t;
  }
  EXPECT_THROW(streamed.Append(all[4]), InputError);  // a time that does not increase
  EXPECT_EQ(streamed.poses().size(), 5u);
}

}  // namespace
}  // namespace diffloc
