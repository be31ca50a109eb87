// paths.json (sim/paths_json.cpp, DESIGN §8): a shoebox's direct path and first reflections with
// their delays, arrival directions and gains as written.
#include "sim/paths_json.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/propagation_paths.h"
#include "scenarios/room_builder.h"

namespace diffloc {
namespace {

TEST(PathsJson, AShoeboxsPathsAsWritten) {
  const Vec3 S(4.5, 3.5, 1.2), R(1.5, 1.5, 0.8);
  PathOptions options;
  options.max_order = 1;
  const auto paths = PathFinder(BuildRoomMesh(BoxRoom{.size = Vec3(6, 5, 3)}), options).Find(S, R);
  const nlohmann::json json = PathsToJson(paths, S, R);
  ASSERT_EQ(json["paths"].size(), 7u);
  EXPECT_EQ(json["bands_hz"].size(), static_cast<std::size_t>(kNumBands));
  EXPECT_EQ(json["source"][0].get<double>(), 4.5);
  int direct = 0;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const auto& p = json["paths"][i];
    EXPECT_EQ(p["kind"], paths[i].kind);
    EXPECT_EQ(p["delay_s"].get<double>(), paths[i].delay_s);
    EXPECT_EQ(p["gain_db"].size(), static_cast<std::size_t>(kNumBands));
    if (p["order"] == 0) {
      ++direct;
      EXPECT_NEAR(p["length_m"].get<double>(), (S - R).norm(), 1e-9);
      EXPECT_NEAR(p["gain_db"][3].get<double>(), -20 * std::log10((S - R).norm()), 1e-6);
      EXPECT_NEAR(p["arrival_dir"][0].get<double>(), (S - R).normalized().x(), 1e-12);
    }
  }
  EXPECT_EQ(direct, 1);
}

}  // namespace
}  // namespace diffloc
