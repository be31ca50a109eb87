// OdasStreamParser: whole objects used however the bytes arrive; faults skipped with their offsets.
#include "core/odas_stream.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace diffloc {
namespace {

std::string Object(long long stamp, double x = 1.0) {
  return "{\"timeStamp\": " + std::to_string(stamp) + ", \"src\": [{\"x\": " + std::to_string(x) +
         ", \"y\": 0.0, \"z\": 0.0, \"E\": 0.9}, {\"x\": 0.0, \"y\": 0.0, \"z\": 0.0, \"E\": "
         "0.0}]}\n";
}

struct Heard {
  std::vector<long long> stamps;
  std::vector<std::string> warnings;
  OdasStreamParser parser{"test", OdasReadOptions{},
                          [this](const OdasHop& h) { stamps.push_back(h.time_stamp); },
                          [this](const std::string& w) { warnings.push_back(w); }};
};

TEST(OdasStream, EveryWholeObjectWhateverTheChunksTheBytesArriveIn) {
  std::string text = "[";
  for (int i = 0; i < 20; ++i) text += Object(i) + (i < 19 ? "," : "]");
  for (const std::size_t chunk : {std::size_t{1}, std::size_t{7}, std::size_t{100}, text.size()}) {
    Heard h;
    for (std::size_t at = 0; at < text.size(); at += chunk)
      h.parser.Feed(std::string_view(text).substr(at, chunk));
    h.parser.End();
    ASSERT_EQ(h.stamps.size(), 20u) << "chunks of " << chunk;
    for (int i = 0; i < 20; ++i) EXPECT_EQ(h.stamps[i], i);
    EXPECT_TRUE(h.warnings.empty()) << h.warnings.front();
    EXPECT_EQ(h.parser.bytes(), text.size());
  }
}

// The known answer of issue 27: a stream cut in the middle of an object, then resumed by a new
// object, uses every whole object before and after; the cut one is named by its byte offset.
TEST(OdasStream, AnObjectCutOffByANewOneIsSkippedAndEveryWholeOneUsed) {
  std::string before, after;
  for (int i = 0; i < 5; ++i) before += Object(i);
  const std::string cut = Object(5);
  for (int i = 6; i < 10; ++i) after += Object(i);
  Heard h;
  h.parser.Feed(before + cut.substr(0, cut.size() / 2) + after);
  h.parser.End();
  EXPECT_EQ(h.stamps, (std::vector<long long>{0, 1, 2, 3, 4, 6, 7, 8, 9}));
  ASSERT_EQ(h.warnings.size(), 1u);
  EXPECT_NE(h.warnings[0].find("byte " + std::to_string(before.size())), std::string::npos)
      << h.warnings[0];
  EXPECT_EQ(h.parser.objects_used(), 9);
  EXPECT_EQ(h.parser.objects_skipped(), 1);
}

TEST(OdasStream, MalformedBackwardsJunkAndUnfinishedAreSkippedWithWarnings) {
  Heard h;
  const std::string first = Object(3);
  h.parser.Feed(first + "garbage " + Object(4) + "{\"timeStamp\": 5, \"src\": [{\"x\": \"no\"}]}" +
                Object(2) + Object(6) + "{\"timeStamp\": 7, \"src\": [");
  h.parser.End();
  EXPECT_EQ(h.stamps, (std::vector<long long>{3, 4, 6}));
  ASSERT_EQ(h.warnings.size(), 4u);
  EXPECT_NE(h.warnings[0].find("byte " + std::to_string(first.size()) + ": text outside"),
            std::string::npos)
      << h.warnings[0];
  EXPECT_NE(h.warnings[1].find("skipped"), std::string::npos) << h.warnings[1];
  EXPECT_NE(h.warnings[2].find("goes backwards"), std::string::npos) << h.warnings[2];
  EXPECT_NE(h.warnings[3].find("ended inside"), std::string::npos) << h.warnings[3];
  // A string holding braces and an escaped quote does not confuse the object's end.
  Heard s;
  s.parser.Feed("{\"timeStamp\": 1, \"note\": \"} {\\\" \", \"src\": []}" + Object(2));
  s.parser.End();
  EXPECT_EQ(s.stamps, (std::vector<long long>{1, 2}));
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
}

}  // namespace
}  // namespace diffloc
