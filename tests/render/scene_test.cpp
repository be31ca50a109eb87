// Pixel facts of a rendered scene (issue 12): the source is marked where the camera projects it.
#include "render/scene.h"

#include <gtest/gtest.h>

#include <cmath>

#include "render/image.h"
#include "scenarios/room_builder.h"
#include "tests/render/render_test_util.h"

namespace diffloc::render {
namespace {

using testing::DarkestSum;
using testing::Distance;

TEST(Scene, MarksTheSourceWhereTheCameraProjectsIt) {
  const Mesh mesh = BuildRoomMesh(PaperRoom());  // 7 × 7 × 3 m, the box in the middle
  SceneContent content;
  content.mesh = &mesh;
  content.source = Vec3(3.5, 5.4, 1.2);
  content.array = Vec3(3.5, 1.4, 0.6);
  content.title = "Known scene";
  const Font font;
  for (bool top : {true, false}) {
    const Camera camera = top ? Camera::TopView(mesh.Bounds(), 800, 500)
                              : Camera::Perspective(mesh.Bounds(), 800, 500);
    const Image image = RenderScene(content, camera, font);
    const auto s = camera.Project(*content.source), a = camera.Project(*content.array);
    ASSERT_TRUE(s && a);
    EXPECT_LT(
        Distance(image.At(static_cast<int>(s->x()), static_cast<int>(s->y())), palette::kOrange),
        30.0)
        << (top ? "top" : "perspective");
    EXPECT_LT(
        Distance(image.At(static_cast<int>(a->x()), static_cast<int>(a->y())), palette::kBlue),
        30.0);
    EXPECT_LT(DarkestSum(image, 300, 0, 500, 40), 150);  // the title
  }
  // Top view: outside the room's footprint the background stays white.
  const Image top = RenderScene(content, Camera::TopView(mesh.Bounds(), 800, 500), font);
  EXPECT_EQ(top.At(795, 5), palette::kWhite);
}

}  // namespace
}  // namespace diffloc::render
