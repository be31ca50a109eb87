#include "bench/cli.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "test_util.h"

namespace diffloc {
namespace {

struct CliResult {
  int code;
  std::string out, err;
};

CliResult RunDiffloc(std::vector<std::string> args) {
  args.insert(args.begin(), "diffloc");
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  const int code = RunCli(static_cast<int>(argv.size()), argv.data(), out, err);
  return {code, out.str(), err.str()};
}

TEST(Cli, WedgesOfThePaperRoom) {
  const CliResult r = RunDiffloc({"wedges", "--room", "paper"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("8 wedges"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("90.0"), std::string::npos);
}

TEST(Cli, WedgesJsonOfTheReconstructedRoom) {
  testing::TempDir dir;
  const std::string path = (dir / "wedges.json").string();
  const CliResult r = RunDiffloc({"wedges", "--room", "paper", "--reconstructed", "--out", path});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto json = nlohmann::json::parse(testing::ReadText(path));
  EXPECT_EQ(json["count"], 8);
  ASSERT_EQ(json["wedges"].size(), 8u);
  EXPECT_NEAR(json["wedges"][0]["theta_w_deg"].get<double>(), 90.0, 2.0);
  EXPECT_NEAR(json["wedges"][0]["n"].get<double>(), 1.5, 0.02);
  EXPECT_EQ(json["wedges"][0]["a"].size(), 3u);
}

TEST(Cli, MeshInfoOfAnExportedRoom) {
  const CliResult r = RunDiffloc({"mesh-info", "--room", "paper"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("triangles:          68"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("closed:             yes"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("wedges:             8"), std::string::npos) << r.out;
}

TEST(Cli, BadInputExitsTwoNamingTheProblem) {
  testing::TempDir dir;
  testing::WriteText(dir / "empty.obj", "");
  testing::WriteText(dir / "garbage.stl", std::string(200, '\x7f'));
  const std::string empty = (dir / "empty.obj").string(), garbage = (dir / "garbage.stl").string();
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"mesh-info", "/nonexistent/room.obj"}, "/nonexistent/room.obj: no such file"},
      {{"wedges", "--mesh", empty}, empty + ": empty file"},
      {{"wedges", "--mesh", garbage}, garbage},
      {{"wedges", "--room", "castle"}, "unknown room 'castle'"},
      {{"wedges"}, "exactly one of --mesh FILE and --room NAME"},
      {{"wedges", "--room", "paper", "--theta-w", "-5"}, "theta_W"},
      {{"wedges", "--room", "paper", "--theta-w", "abc"}, "--theta-w"},
      {{"wedges", "--room", "paper", "--bogus"}, "--bogus"},
      {{"mesh-info", "--room", "paper", "--interior", "1,2"}, "--interior"},
      {{"frobnicate"}, "frobnicate"},
      {{}, "subcommand"},
  };
  for (const auto& [args, expected] : cases) {
    const CliResult r = RunDiffloc(args);
    EXPECT_EQ(r.code, 2) << expected << "\n" << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
  }
}

TEST(Cli, HelpExitsZero) {
  const CliResult r = RunDiffloc({"--help"});
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("wedges"), std::string::npos);
}

}  // namespace
}  // namespace diffloc
