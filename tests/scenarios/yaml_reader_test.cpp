// Strict reading of one YAML mapping (scenarios/yaml_reader.cpp): values with their fallbacks,
// and errors that give file, line and the dotted key.
#include "scenarios/yaml_reader.h"

#include <gtest/gtest.h>

#include <string>

#include "core/error.h"
#include "tests/test_util.h"

namespace diffloc {
namespace {

// `read` must throw InputError with exactly `message`.
template <class F>
void ExpectMessage(F read, const std::string& message) {
  EXPECT_EQ(testing::InputErrorMessage(read), message);
}

TEST(YamlReader, ValuesFallbacksAndNestedMaps) {
  YamlMap top(YAML::Load("a: 1.5\nn: 3\nflag: true\nname: cube\nroom:\n  size: [7, 6, 3]\n"),
              "s.yaml", "");
  EXPECT_EQ(top.Number("a", 0), 1.5);
  EXPECT_EQ(top.Number("absent", 4.5), 4.5);
  EXPECT_EQ(top.Integer("n", 0), 3);
  EXPECT_TRUE(top.Boolean("flag", false));
  EXPECT_EQ(top.String("name", "", {"cube", "sphere"}), "cube");
  YamlMap room = top.Map("room");
  EXPECT_EQ(room.Vector3("size", Vec3::Zero()), Vec3(7, 6, 3));
  room.Finish();
  EXPECT_NO_THROW(top.Finish());
  EXPECT_FALSE(top.Map("none").Has("x"));
}

TEST(YamlReader, ErrorsGiveFileLineAndDottedKey) {
  const YAML::Node node =
      YAML::Load("a: x\nn: 2.5\nname: ball\nroom:\n  size: [7, 6]\n  extra: 1\n");
  ExpectMessage([&] { YamlMap(node, "s.yaml", "").Number("a", 0); },
                "s.yaml:1: a: 'x' is not a number");
  ExpectMessage([&] { YamlMap(node, "s.yaml", "").Integer("n", 0); },
                "s.yaml:2: n: expected a whole number");
  EXPECT_THROW(YamlMap(node, "s.yaml", "").String("name", "", {"cube"}), InputError);
  ExpectMessage(
      [&] {
        YamlMap top(node, "s.yaml", "");
        YamlMap room = top.Map("room");
        room.Vector3("size", Vec3::Zero());
      },
      "s.yaml:5: room.size: expected [x, y, z]");
  ExpectMessage(
      [&] {
        YamlMap top(node, "s.yaml", "");
        YamlMap room = top.Map("room");
        room.Finish();
      },
      "s.yaml:5: room.size: unknown key");
}

}  // namespace
}  // namespace diffloc
