// The wedge index: a query returns exactly the wedges whose boxes meet the query box.
#include "core/wedge_index.h"

#include <gtest/gtest.h>

#include <random>

#include "core/random_vec3.h"

namespace diffloc {
namespace {

// The grid (many wedges) and the direct scan (few) both return exactly the wedges whose
// bounding boxes meet the query box, sorted, each once.
// The same on wedges spread over 10 km, where 0.5 m cells would be 10^12 of them: the index
// builds (its cells grow) and still answers exactly.
void CheckQueries(double extent_m, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const double s = extent_m / 10.0;
  std::uniform_real_distribution<double> u(0.0, extent_m), len(-1.5 * s, 1.5 * s);
  for (const std::size_t count : {std::size_t{20}, std::size_t{300}}) {
    std::vector<Wedge> wedges(count);
    for (Wedge& w : wedges) {
      w.a = Vec3(u(rng), u(rng), 0.3 * u(rng));
      w.b = w.a + DrawVec3(len, rng);
    }
    const WedgeIndex index(wedges, 0.5);
    for (int q = 0; q < 200; ++q) {
      const Vec3 c(u(rng), u(rng), 0.3 * u(rng));
      const Vec3 h = DrawVec3(len, rng).cwiseAbs();
      const Box3 box(c - h, c + h);
      std::vector<int> expected;
      for (std::size_t i = 0; i < count; ++i)
        if (Box3(wedges[i].a).extend(wedges[i].b).intersects(box))
          expected.push_back(static_cast<int>(i));
      ASSERT_EQ(index.Query(box), expected) << count << " wedges, query " << q;
    }
  }
}

TEST(WedgeIndex, QueryIsExactlyTheWedgesWhoseBoxesMeetTheBox) { CheckQueries(10.0, 11); }

TEST(WedgeIndex, AHugeMeshGetsLargerCellsAndTheSameAnswers) { CheckQueries(1e4, 12); }

}  // namespace
}  // namespace diffloc
