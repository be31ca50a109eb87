// The paper's Table I beside the suite (bench/eval/paper_numbers.cpp): a built-in heard through any
// front end reproduces its scene's case; a scenario of the user's is its own case.
#include "bench/eval/paper_numbers.h"

#include <gtest/gtest.h>

namespace diffloc {
namespace {

TEST(PaperNumbers, EveryFrontEndOfAPaperSceneGetsItsRow) {
  EXPECT_EQ(PaperCase("static-clap-nlos-onset"), "static-clap-nlos");
  EXPECT_EQ(PaperCase("moving-clap-srp"), "moving-clap");
  EXPECT_EQ(PaperCase("static-clap-nlos-furnished-srp"), "static-clap-nlos-furnished");
  EXPECT_EQ(PaperCase("my-scene-srp"), "my-scene-srp");  // not a built-in: its own case
  ASSERT_TRUE(PaperNumbers("static-speech-nlos-onset").has_value());
  EXPECT_EQ(PaperNumbers("static-speech-nlos-onset")->da, 0.82);
  EXPECT_EQ(PaperNumbers("moving-clap-srp")->da_nlos, 0.95);
  EXPECT_FALSE(PaperNumbers("static-clap-nlos-furnished-srp").has_value());
  EXPECT_FALSE(PaperNumbers("l-corridor-clap").has_value());
}

}  // namespace
}  // namespace diffloc
