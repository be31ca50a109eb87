// When a source is active: claps on the second, speech in talk spurts, the same for one seed.
#include "sim/source_signal.h"

#include <gtest/gtest.h>

namespace diffloc {
namespace {

TEST(Activity, ClapsAndSpeech) {
  const ActivityOptions options;
  const Activity claps(SignalKind::kClap, 30.0, options, 1);
  EXPECT_EQ(claps.intervals().size(), 30u);
  EXPECT_TRUE(claps.Active(0.52));
  EXPECT_FALSE(claps.Active(0.7));
  const Activity speech(SignalKind::kSpeechMale, 30.0, options, 4);
  const Activity same(SignalKind::kSpeechMale, 30.0, options, 4);
  const Activity other(SignalKind::kSpeechMale, 30.0, options, 5);
  EXPECT_EQ(speech.intervals(), same.intervals());
  EXPECT_NE(speech.intervals(), other.intervals());
  double talking = 0;
  for (const auto& [a, b] : speech.intervals()) {
    EXPECT_GE(b - a, 0.0);
    talking += b - a;
  }
  EXPECT_GT(talking / 30.0, 0.6);  // talk 1–3 s, pause 0.3–1 s: ~75 % of the time
  EXPECT_LT(talking / 30.0, 0.9);
}

TEST(Activity, DefaultOptionsAreValid) {
  std::string why;
  EXPECT_TRUE(ActivityOptions{}.IsValid(&why)) << why;
}

}  // namespace
}  // namespace diffloc
