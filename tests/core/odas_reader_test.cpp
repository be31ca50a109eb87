// Reading ODAS SSL output: concatenated objects, optional delays, and bad input named by line.
#include "core/odas_reader.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace diffloc {
namespace {

void ExpectOdasError(const std::string& text, const std::string& what) {
  try {
    ParseOdasSsl(text, "ssl.json");
    ADD_FAILURE() << "accepted: " << text;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("ssl.json"), std::string::npos) << e.what();
  }
}

TEST(OdasReader, ConcatenatedObjectsWithOrWithoutNewlines) {
  const std::string a =
      R"({"timeStamp": 3, "src": [{"x": 0, "y": 2, "z": 0, "E": 0.8}, {"x": 0, "y": 0, "z": 0, "E": 0}, {"x": 1, "y": 0, "z": 0, "E": 0.1}]})";
  const std::string b = R"({"timeStamp": 4, "src": [{"x": 0.6, "y": 0.8, "z": 0.0, "E": 0.5}]})";
  for (const std::string& text : {a + "\n" + b + "\n", a + b, "[" + a + ",\n" + b + "]"}) {
    const auto hops = ParseOdasSsl(text, "ssl.json");
    ASSERT_EQ(hops.size(), 2u);
    EXPECT_EQ(hops[0].time_stamp, 3);
    EXPECT_NEAR(hops[0].time_s, 3 * 0.008, 1e-12);
    ASSERT_EQ(hops[0].directions.size(), 1u);  // the zero vector and the weak one are dropped
    EXPECT_TRUE(hops[0].directions[0].direction.isApprox(Vec3(0, 1, 0)));  // normalised
    EXPECT_EQ(hops[1].directions.size(), 1u);
  }
  OdasReadOptions options;
  options.hop_s = 0.016;
  options.energy_threshold = 0.05;
  const auto hops = ParseOdasSsl(a, "ssl.json", options);
  EXPECT_EQ(hops[0].directions.size(), 2u);
  EXPECT_NEAR(hops[0].time_s, 0.048, 1e-12);
}

TEST(OdasReader, RejectsBadInputNamingTheLine) {
  ExpectOdasError("", "no ODAS frames");
  ExpectOdasError(R"({"timeStamp": 1, "src": [)", "truncated");
  ExpectOdasError("{\"timeStamp\": 1, \"src\": []}\n{\"timeStamp\": 1, \"src\": [{\"x\": NaN}]}",
                  "ssl.json:2: malformed JSON");
  ExpectOdasError(R"({"timeStamp": 1, "src": [{"x": 1, "y": 0, "z": 0}]})", "missing \"E\"");
  ExpectOdasError(R"({"timeStamp": 1, "src": [{"x": "a", "y": 0, "z": 0, "E": 1}]})",
                  "not a number");
  ExpectOdasError(R"({"timeStamp": 1, "src": [{"x": 1, "y": 0, "z": 0, "E": 1.5}]})", "[0, 1]");
  ExpectOdasError(R"({"src": []})", "timeStamp");
  ExpectOdasError("{\"timeStamp\": 5, \"src\": []}\n{\"timeStamp\": 4, \"src\": []}",
                  "ssl.json:2: timeStamp 4 goes backwards");
  ExpectOdasError("garbage", "expected a JSON object");
  ExpectOdasError(R"({"timeStamp": 1, "src": [{"x": 1e999, "y": 0, "z": 0, "E": 1}]})",
                  "ssl.json:1");
  EXPECT_THROW(ReadOdasSsl("/nonexistent/ssl.json"), InputError);
}

// Found by fuzz_odas: a timeStamp of 1e62 overflowed the integer hop count (undefined behaviour).
TEST(OdasReader, AbsurdTimeStampIsAnInputError) {
  const std::string text = R"({"timeStamp": 1e62, "src": []})";
  try {
    ParseOdasSsl(text, "huge.json", {});
    ADD_FAILURE() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("beyond 1e9 hops"), std::string::npos) << e.what();
  }
  EXPECT_EQ(ParseOdasSsl(R"({"timeStamp": 1000000000, "src": []})", "ok.json", {}).size(), 1u);
}

TEST(OdasReader, ReadsOptionalDelaysAndAnyNumberOfEntries) {
  const std::string text =
      R"({"timeStamp": 3, "src": [{"x": 1, "y": 0, "z": 0, "E": 0.5}, {"x": 0, "y": 0, "z": 0, "E": 0},
                               {"x": 0, "y": 0, "z": 0, "E": 0}, {"x": 0, "y": 1, "z": 0, "E": 0.2}]}
{"timeStamp": 3, "src": [{"x": 0, "y": 1, "z": 0, "E": 0.12, "delay_ms": 0},
                         {"x": 0, "y": 0, "z": 1, "E": 0.11, "delay_ms": 4.25},
                         {"x": 1, "y": 1, "z": 0, "E": 0.15, "delay_ms": 6.5},
                         {"x": 1, "y": 0, "z": 1, "E": 0.13, "delay_ms": 9},
                         {"x": 0, "y": 1, "z": 1, "E": 0.14, "delay_ms": 12}]})";
  const std::vector<OdasHop> hops = ParseOdasSsl(text, "t.json");
  ASSERT_EQ(hops.size(), 2u);
  // The ordinary object: as ODAS output reads today (E 0.2 and the empty slots dropped).
  ASSERT_EQ(hops[0].directions.size(), 1u);
  EXPECT_FALSE(hops[0].directions[0].delay_ms);
  // The onset's object: five arrivals, kept below 0.3 (their own threshold is 0), delays read.
  ASSERT_EQ(hops[1].directions.size(), 5u);
  EXPECT_EQ(hops[1].time_stamp, 3);
  EXPECT_DOUBLE_EQ(*hops[1].directions[1].delay_ms, 4.25);
  OdasReadOptions strict;
  strict.onset_energy_threshold = 0.14;
  EXPECT_EQ(ParseOdasSsl(text, "t.json", strict)[1].directions.size(), 2u);
  for (const char* bad :
       {R"({"timeStamp": 1, "src": [{"x": 1, "y": 0, "z": 0, "E": 0.5, "delay_ms": -1}]})",
        R"({"timeStamp": 1, "src": [{"x": 1, "y": 0, "z": 0, "E": 0.5, "delay_ms": "4"}]})",
        R"({"timeStamp": 1, "src": [{"x": 1, "y": 0, "z": 0, "E": 0.5, "delay_ms": 5000}]})"}) {
    try {
      ParseOdasSsl(bad, "bad.json");
      FAIL() << "accepted " << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("bad.json:1: \"delay_ms\""), std::string::npos)
          << e.what();
    }
  }
}

// A direction's spread (issue 24) is an optional field: read when there, absent otherwise, and a
// value outside (0, 90] degrees is refused naming the key.
TEST(OdasReader, ReadsTheOptionalSpreadAndRefusesABadOne) {
  const auto hops = ParseOdasSsl(
      R"({"timeStamp": 1, "src": [{"x": 0, "y": 1, "z": 0, "E": 0.5, "spread_deg": 12.5},
                                 {"x": 1, "y": 0, "z": 0, "E": 0.4}]})",
      "s.json");
  ASSERT_EQ(hops.size(), 1u);
  ASSERT_EQ(hops[0].directions.size(), 2u);
  ASSERT_TRUE(hops[0].directions[0].spread_deg);
  EXPECT_EQ(*hops[0].directions[0].spread_deg, 12.5);
  EXPECT_FALSE(hops[0].directions[1].spread_deg);
  for (const char* bad : {"0", "-3", "91", "\"wide\""})
    ExpectOdasError(std::string(R"({"timeStamp": 1, "src": [{"x": 1, "y": 0, "z": 0, "E": 1, )") +
                        "\"spread_deg\": " + bad + "}]}",
                    "spread_deg");
}

TEST(OdasReader, DefaultOptionsAreValid) {
  std::string why;
  EXPECT_TRUE(OdasReadOptions{}.IsValid(&why)) << why;
}

}  // namespace
}  // namespace diffloc
