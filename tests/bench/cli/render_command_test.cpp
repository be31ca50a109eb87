// `diffloc render`: what it refuses (naming the input it needs), and your own data drawn where the
// camera puts it — a mesh, the array's pose, estimates and truth from files (issue: your own
// recording, end to end).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/localizer.h"
#include "core/mesh_loader.h"
#include "render/image.h"
#include "render/scene.h"
#include "scenarios/simulation.h"
#include "tests/bench/cli/cli_test_util.h"
#include "tests/render/render_test_util.h"
#include "tests/test_util.h"

namespace diffloc {
namespace {

using render::palette::kBlue;
using render::palette::kSkyBlue;
using render::testing::DarkestSum;
using render::testing::Distance;
using testing::CliResult;
using testing::RunDiffloc;

TEST(RenderCommand, RefusesWhatItCannotDrawNamingTheInput) {
  const testing::TempDir dir;
  testing::WriteText(dir / "room.obj", testing::RoomObj(1));
  const std::string mesh = (dir / "room.obj").string();
  testing::ExpectExitTwoNaming(testing::BadInputCases{
      {{"render", "bogus", "--results", "x"}, "'bogus' is not a figure"},
      {{"render", "suite"}, "needs --results"},
      {{"render", "scene-top"}, "needs --scenario NAME, or your own data (--mesh FILE"},
      {{"render", "error-time"}, "--estimates FILE --truth FILE"},
      {{"render", "scene-top", "--pose", "3.5,1.4,0.6"}, "needs --scenario NAME, or --mesh"},
      {{"render", "error-time", "--mesh", mesh}, "needs --estimates FILE and --truth FILE"},
      {{"render", "suite", "--mesh", mesh}, "draws from --results DIR only"},
      {{"render", "scene-top", "--scenario", "static-clap-nlos", "--mesh", mesh}, "not both"},
      {{"render", "scene-top", "--mesh", mesh, "--poses", (dir / "none.txt").string()}, "none.txt"},
      {{"render", "nd-sweep", "--results", (dir / "none").string()}, "nd_sweep.csv: no such file"},
      {{"render", "onsets", "--scenario", "static-clap-nlos"}, "not kind onset"},
      {{"render", "scene-top", "--scenario", "static-clap-nlos", "--size", "10x10"},
       "--size 10x10"},
      {{"render", "scene-top", "--scenario", "static-clap-nlos", "--size", "wide"},
       "WIDTHxHEIGHT"}});
  const CliResult ok = RunDiffloc({"render", "scene-top", "--scenario", "static-clap-nlos",
                                   "--size", "400x250", "--out", (dir / "s.png").string()});
  ASSERT_EQ(ok.code, 0) << ok.err;
  const render::Image image = render::ReadPng(dir / "s.png");
  EXPECT_EQ(image.width(), 400);
  EXPECT_EQ(image.height(), 250);
}

// A top view of your own files: the estimates and the array at the pixels the top-view camera of
// the mesh projects them to, tick labels under the room and left of it, the legend beside it.
TEST(RenderCommand, DrawsYourOwnEstimatesWhereTheCameraProjectsThemWithAxes) {
  const testing::TempDir dir;
  testing::WriteText(dir / "room.obj", testing::RoomObj(1));
  std::vector<WindowEstimate> estimates(3);
  for (int i = 0; i < 3; ++i) estimates[i].t = 0.1 + 0.2 * i;
  estimates[0].has_observations = estimates[0].converged = true;
  estimates[0].position = Vec3(3.5, 5.5, 1.2);
  estimates[2].has_observations = estimates[2].converged = true;
  estimates[2].position = Vec3(1.0, 6.0, 1.0);
  testing::WriteText(dir / "est.csv", EstimatesToCsv(estimates));
  std::vector<TruthSample> truth;
  for (int i = 0; i < 7; ++i) truth.push_back({0.1 * i, Vec3(3.5, 5.4, 1.2), true, false});
  testing::WriteText(dir / "truth.csv", TruthToCsv(truth));
  // A robot that stood still: TUM poses at one position.
  testing::WriteText(dir / "poses.txt", "0.0 3.5 1.4 0.6 0 0 0 1\n1.0 3.5 1.4 0.6 0 0 0 1\n");
  const std::string png = (dir / "top.png").string();
  const CliResult r = RunDiffloc({"render", "scene-top", "--mesh", (dir / "room.obj").string(),
                                  "--poses", (dir / "poses.txt").string(), "--estimates",
                                  (dir / "est.csv").string(), "--size", "800x500", "--out", png});
  ASSERT_EQ(r.code, 0) << r.err;
  const render::Image image = render::ReadPng(png);
  ASSERT_EQ(image.width(), 800);
  ASSERT_EQ(image.height(), 500);
  MeshLoadOptions options;
  options.orientation.interior_point = Vec3(3.5, 1.4, 0.6);
  const Mesh mesh = LoadMesh(dir / "room.obj", options);
  const render::Camera camera = render::Camera::TopView(mesh.Bounds(), 800, 500);
  for (const Vec3& p : {estimates[0].position, estimates[2].position}) {
    const auto q = camera.Project(p);
    ASSERT_TRUE(q);
    EXPECT_LT(Distance(image.At(static_cast<int>(q->x()), static_cast<int>(q->y())), kSkyBlue),
              40.0)
        << p.transpose();
  }
  const auto array = camera.Project(Vec3(3.5, 1.4, 0.6));
  EXPECT_LT(Distance(image.At(static_cast<int>(array->x()), static_cast<int>(array->y())), kBlue),
            40.0);
  // Tick labels: text under the room's lower side at x = 0 and 7 m, left of its left side at
  // y = 0 and 6 m (ticks every 2 m).
  const auto low = *camera.Project(Vec3(0, 0, 3)), high = *camera.Project(Vec3(7, 7, 3));
  for (double x : {low.x(), high.x()})
    EXPECT_LT(DarkestSum(image, x - 6, low.y() + 8, x + 6, low.y() + 30), 200) << x;
  for (double y : {low.y(), camera.Project(Vec3(0, 6, 3))->y()})
    EXPECT_LT(DarkestSum(image, low.x() - 40, y - 4, low.x() - 8, y + 4), 200) << y;
  // The legend's column starts right of the room, and holds text.
  EXPECT_GT(camera.legend_left_px, high.x());
  EXPECT_LT(DarkestSum(image, camera.legend_left_px, 40, 800, 200), 200);

  // error-time from the same files: the PNG at the size asked.
  const std::string plot = (dir / "et.png").string();
  const CliResult e =
      RunDiffloc({"render", "error-time", "--estimates", (dir / "est.csv").string(), "--truth",
                  (dir / "truth.csv").string(), "--size", "640x400", "--out", plot});
  ASSERT_EQ(e.code, 0) << e.err;
  EXPECT_EQ(render::ReadPng(plot).width(), 640);
}

}  // namespace
}  // namespace diffloc
