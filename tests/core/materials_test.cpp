// Surface materials (sim/materials.cpp, DESIGN §6.2): the table, the reflection factor √(1 − α),
// lookup ignoring case, and the fallback for names the table does not know.
#include "core/materials.h"

#include <gtest/gtest.h>

#include <cmath>

namespace diffloc {
namespace {

TEST(Materials, TableLookupAndReflectionFactor) {
  EXPECT_EQ(MaterialTable().size(), 8u);  // seven materials and "rigid"
  for (const Material& m : MaterialTable())
    for (double a : m.absorption) {
      EXPECT_GE(a, 0.0) << m.name;
      EXPECT_LT(a, 1.0) << m.name;
    }
  const Material* carpet = FindMaterial("Carpet");
  ASSERT_NE(carpet, nullptr);
  EXPECT_EQ(carpet->name, "carpet");
  const BandArray r = carpet->ReflectionFactor();
  for (int b = 0; b < kNumBands; ++b)
    EXPECT_DOUBLE_EQ(r[b], std::sqrt(1.0 - carpet->absorption[b]));
  EXPECT_EQ(FindMaterial("rigid")->ReflectionFactor()[3], 1.0);
  EXPECT_EQ(FindMaterial("DefaultMaterial"), nullptr);
}

TEST(Materials, UnknownNamesFallBackAndAreReportedOnce) {
  std::vector<std::string> names = {"plaster", "DefaultMaterial", "wall_01", "DefaultMaterial"};
  const auto replaced = ReplaceUnknownMaterials(&names, "plaster");
  EXPECT_EQ(replaced, (std::vector<std::string>{"DefaultMaterial", "wall_01"}));
  EXPECT_EQ(names, (std::vector<std::string>(4, "plaster")));
  std::vector<std::string> known = {"wood", "Glass"};
  EXPECT_TRUE(ReplaceUnknownMaterials(&known, "plaster").empty());
  EXPECT_EQ(known, (std::vector<std::string>{"wood", "Glass"}));
}

}  // namespace
}  // namespace diffloc
