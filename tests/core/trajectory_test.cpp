// Robot trajectories: interpolation between poses and TUM files with their errors.
#include "core/trajectory.h"

#include <gtest/gtest.h>

#include <numbers>

#include "core/error.h"
#include "tests/test_util.h"

namespace diffloc {
namespace {

TEST(Trajectory, InterpolatesPositionsAndSlerpsRotations) {
  const Eigen::Quaterniond q0 = Eigen::Quaterniond::Identity();
  const Eigen::Quaterniond q1(Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitZ()));
  const Trajectory t({{0.0, {Vec3(0, 0, 0), q0}}, {2.0, {Vec3(2, 4, 0), q1}}});
  const Pose mid = t.At(1.0);
  EXPECT_TRUE(mid.position.isApprox(Vec3(1, 2, 0)));
  EXPECT_NEAR(Eigen::AngleAxisd(mid.orientation).angle(), std::numbers::pi / 4, 1e-12);
  EXPECT_THROW(t.At(3.0), InputError);
  EXPECT_TRUE(Trajectory::Fixed({Vec3(1, 1, 1), q0}).At(1e6).position.isApprox(Vec3(1, 1, 1)));
}

TEST(Trajectory, TumFilesAndTheirErrors) {
  testing::TempDir dir;
  testing::WriteText(dir / "ok.txt", "# t x y z qx qy qz qw\n0 0 0 0 0 0 0 1\n\n1 1 0 0 0 0 0 2\n");
  TumReadSummary summary;
  const Trajectory t = ReadTumTrajectory(dir / "ok.txt", &summary);
  EXPECT_EQ(summary.poses, 2u);
  EXPECT_EQ(summary.normalised_quaternions, 1u);  // "0 0 0 2" normalised, and said so
  EXPECT_NEAR(t.At(1.0).orientation.norm(), 1.0, 1e-12);
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"0 0 0 0 0 0 0\n", ":1: expected 8 numbers"},
      {"0 0 0 0 0 0 0 x\n", ":1: 'x' is not a number"},
      {"0 0 0 nan 0 0 0 1\n", ":1: non-finite"},
      {"0 0 0 0 0 0 0 0\n", ":1: zero quaternion"},
      {"1 0 0 0 0 0 0 1\n0.5 0 0 0 0 0 0 1\n", ":2: timestamp"},
      {"# nothing\n", "no poses"},
  };
  for (const auto& [text, what] : bad) {
    testing::WriteText(dir / "bad.txt", text);
    try {
      ReadTumTrajectory(dir / "bad.txt");
      ADD_FAILURE() << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(ParsePose("1,2", "--pose"), InputError);
  EXPECT_THROW(ParsePose("1,2,3,0,0,0,0", "--pose"), InputError);
  EXPECT_TRUE(ParsePose("1,2,3", "--pose").position.isApprox(Vec3(1, 2, 3)));
}

}  // namespace
}  // namespace diffloc
