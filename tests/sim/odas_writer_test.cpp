// Writing ODAS-format output: onset objects list their arrivals with delays and read back.
#include "sim/odas_writer.h"

#include <gtest/gtest.h>

#include "core/odas_reader.h"

namespace diffloc {
namespace {

TEST(OdasWriter, OnsetObjectsListTheirArrivalsWithDelaysAndRoundTrip) {
  OdasFrame hop{7, {{Vec3::UnitX(), 0.8, std::nullopt}}, false};
  OdasFrame onset{7, {{Vec3::UnitY(), 0.1, 0.0}, {Vec3::UnitZ(), 0.12, 3.4567}}, true};
  const std::string text = WriteOdasSsl({hop, onset}, 4);
  const std::vector<OdasHop> read = ParseOdasSsl(text, "w.json");
  ASSERT_EQ(read.size(), 2u);
  EXPECT_EQ(read[0].directions.size(), 1u);
  ASSERT_EQ(read[1].directions.size(), 2u);
  EXPECT_NEAR(*read[1].directions[1].delay_ms, 3.457, 1e-9);  // written to the microsecond
  EXPECT_EQ(text.find("delay_ms"), text.find("\n") + text.substr(text.find("\n")).find("delay_ms"))
      << "the ordinary hop carries no delay";
}

}  // namespace
}  // namespace diffloc
