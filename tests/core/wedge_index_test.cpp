// The wedge index: a query returns exactly the wedges whose boxes meet the query box.
#include "core/wedge_index.h"

#include <gtest/gtest.h>

#include <random>

namespace diffloc {
namespace {

// The grid (many wedges) and the direct scan (few) both return exactly the wedges whose
// bounding boxes meet the query box, sorted, each once.
TEST(WedgeIndex, QueryIsExactlyTheWedgesWhoseBoxesMeetTheBox) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 10.0), len(-1.5, 1.5);
  for (const std::size_t count : {std::size_t{20}, std::size_t{300}}) {
    std::vector<Wedge> wedges(count);
    for (Wedge& w : wedges) {
      w.a = Vec3(u(rng), u(rng), 0.3 * u(rng));
      w.b = w.a + Vec3(len(rng), len(rng), len(rng));
    }
    const WedgeIndex index(wedges, 0.5);
    for (int q = 0; q < 200; ++q) {
      const Vec3 c(u(rng), u(rng), 0.3 * u(rng));
      const Vec3 h = Vec3(len(rng), len(rng), len(rng)).cwiseAbs();
      const Box3 box(c - h, c + h);
      std::vector<int> expected;
      for (std::size_t i = 0; i < count; ++i)
        if (Box3(wedges[i].a).extend(wedges[i].b).intersects(box))
          expected.push_back(static_cast<int>(i));
      ASSERT_EQ(index.Query(box), expected) << count << " wedges, query " << q;
    }
  }
}

}  // namespace
}  // namespace diffloc
