// wedges.json (core/wedge_json.cpp, DESIGN §8): the paper room's eight wedges with their frame,
// lengths and angles in degrees.
#include "core/wedge_json.h"

#include <gtest/gtest.h>

#include <cmath>

#include "scenarios/room_builder.h"

namespace diffloc {
namespace {

TEST(WedgeJson, ThePaperRoomsEightWedgesInDegrees) {
  const WedgeOptions options;
  const std::vector<Wedge> wedges = ExtractWedges(BuildRoomMesh(PaperRoom()), options);
  const nlohmann::json json = WedgesToJson(wedges, options);
  EXPECT_EQ(json["count"], 8);
  EXPECT_EQ(json["theta_W_deg"].get<double>(), options.theta_W_deg);
  ASSERT_EQ(json["wedges"].size(), 8u);
  double total_length = 0;
  for (std::size_t i = 0; i < wedges.size(); ++i) {
    const auto& w = json["wedges"][i];
    EXPECT_NEAR(w["theta_w_deg"].get<double>(), 90.0, 1e-9);
    EXPECT_NEAR(w["n"].get<double>(), 1.5, 1e-12);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(w["a"][k].get<double>(), wedges[i].a[k]);
      EXPECT_EQ(w["e_z"][k].get<double>(), wedges[i].e_z[k]);
    }
    total_length += w["length_m"].get<double>();
  }
  EXPECT_NEAR(total_length, 4 * 2.0 + 2 * 1.6 + 2 * 0.8, 1e-9);  // four posts, the top's edges
}

}  // namespace
}  // namespace diffloc
