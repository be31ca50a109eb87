// The figures (bench/eval/figures.cpp, DESIGN §13): the kinds and what each needs, a figure drawn
// from the committed results at the size asked, and the errors that name what is missing.
#include "bench/eval/figures.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/error.h"
#include "tests/test_util.h"

namespace diffloc {
namespace {

void ExpectBadFigure(const FigureRequest& request, const std::string& what) {
  try {
    RenderFigure(request);
    ADD_FAILURE() << "rendered " << request.kind;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(Figures, KindsAndWhatEachNeeds) {
  EXPECT_EQ(FigureKinds().size(), 6u);
  EXPECT_TRUE(FigureNeedsScenario("scene-top"));
  EXPECT_TRUE(FigureNeedsScenario("onsets"));
  EXPECT_FALSE(FigureNeedsScenario("nd-sweep"));
  EXPECT_FALSE(FigureNeedsScenario("suite"));
  FigureRequest r;
  r.kind = "histogram";
  ExpectBadFigure(r, "'histogram' is not a figure");
  r.kind = "scene-top";
  ExpectBadFigure(r, "needs --scenario");
  const testing::TempDir empty;
  r.kind = "nd-sweep";
  r.results = empty.path();
  ExpectBadFigure(r, empty.path().string());
}

TEST(Figures, TheNdSweepFromTheCommittedResultsAtTheSizeAsked) {
  FigureRequest r;
  r.kind = "nd-sweep";
  r.results = std::filesystem::path(DIFFLOC_SOURCE_DIR) / "results";
  r.width = 640;
  r.height = 400;
  const render::Image image = RenderFigure(r);
  EXPECT_EQ(image.width(), 640);
  EXPECT_EQ(image.height(), 400);
  int coloured = 0;  // pixels of the curves (not grey: r, g, b apart)
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const render::Rgb c = image.At(x, y);
      coloured += std::max({c.r, c.g, c.b}) - std::min({c.r, c.g, c.b}) > 60;
    }
  EXPECT_GT(coloured, 500);
}

}  // namespace
}  // namespace diffloc
