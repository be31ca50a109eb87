// `diffloc live`: the localizer on a stream gives `localize`'s estimates row for row; a stream over
// a loopback socket that drops in the middle of an object and reconnects loses only that object.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "core/csv.h"
#include "tests/bench/cli/cli_test_util.h"
#include "tests/test_util.h"

namespace diffloc {
namespace {

using testing::CliResult;
using testing::RunDiffloc;

// A short simulation of the paper's hidden clap: observations.json, poses.txt, the mesh.
std::string Simulate(const testing::TempDir& dir) {
  testing::WriteText(dir / "scene.yaml", testing::PaperRoomScene("live", 6, "1.5, 5.0, 1.2"));
  const std::string out = (dir / "sim").string();
  EXPECT_EQ(RunDiffloc({"simulate", (dir / "scene.yaml").string(), "--out", out}).code, 0);
  return out;
}

std::vector<nlohmann::json> Lines(const std::string& text) {
  std::vector<nlohmann::json> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));
  return lines;
}

TEST(LiveCommand, AStreamedFileGivesLocalizesEstimatesRowForRow) {
  const testing::TempDir dir;
  const std::string sim = Simulate(dir);
  const std::vector<std::string> common = {
      "--mesh", sim + "/localizer_mesh.ply", "--poses", sim + "/poses.txt", "--seed", "4"};
  std::vector<std::string> localize = {"localize", "--observations", sim + "/observations.json",
                                       "--out", (dir / "est.csv").string()};
  localize.insert(localize.end(), common.begin(), common.end());
  ASSERT_EQ(RunDiffloc(localize).code, 0);
  std::vector<std::string> live = {"live", "--odas", sim + "/observations.json", "--idle-s", "0.3"};
  live.insert(live.end(), common.begin(), common.end());
  const CliResult r = RunDiffloc(live);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::vector<nlohmann::json> lines = Lines(r.out);
  const CsvTable table = ReadCsvFile(dir / "est.csv");
  ASSERT_EQ(lines.size(), table.rows.size());
  int estimates = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::vector<std::string>& row = table.rows[i];  // t,x,y,z,converged,gv,axis_m,ess,…
    EXPECT_NEAR(lines[i]["t"].get<double>(), std::stod(row[0]), 1e-9);
    ASSERT_EQ(lines[i]["converged"].get<bool>(), row[4] == "1") << "window " << i;
    if (row[4] == "1") {
      ++estimates;
      for (const auto& [k, column] : {std::pair{"x", 1}, std::pair{"y", 2}, std::pair{"z", 3}})
        EXPECT_NEAR(lines[i][k].get<double>(), std::stod(row[column]), 5e-5) << "window " << i;
    } else {
      EXPECT_TRUE(lines[i]["x"].is_null());
    }
    EXPECT_NEAR(lines[i]["axis_m"].get<double>(), std::stod(row[6]),
                1e-3 * std::max(1.0, std::stod(row[6])));
  }
  EXPECT_GT(estimates, 3);
}

// A free loopback port (bound once, released for live to bind).
int FreePort() {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t n = sizeof a;
  ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &n);
  ::close(s);
  return ntohs(a.sin_port);
}

// Connects to 127.0.0.1:port (retrying for up to 5 s while live starts), sends `bytes`, closes.
bool Send(int port, const std::string& bytes) {
  for (int attempt = 0; attempt < 250; ++attempt) {
    const int s = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::connect(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0) {
      std::size_t sent = 0;
      while (sent < bytes.size()) {
        const ssize_t n = ::send(s, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
        if (n <= 0) break;
        sent += static_cast<std::size_t>(n);
      }
      ::close(s);
      return sent == bytes.size();
    }
    ::close(s);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

TEST(LiveCommand, ALoopbackStreamThatDropsMidObjectLosesOnlyThatObject) {
  const testing::TempDir dir;
  const std::string sim = Simulate(dir);
  const std::string text = testing::ReadText(sim + "/observations.json");
  // Cut at the start of an object in the middle, plus half of that object.
  const std::size_t middle = text.find("{\"timeStamp\"", text.size() / 2);
  ASSERT_NE(middle, std::string::npos);
  const std::size_t next = text.find("{\"timeStamp\"", middle + 1);
  const long long objects = [&] {
    long long n = 0;
    for (std::size_t at = 0; (at = text.find("\"timeStamp\"", at)) != std::string::npos; ++at) ++n;
    return n;
  }();
  const int port = FreePort();
  CliResult r{};
  std::thread live([&] {
    r = RunDiffloc({"live", "--mesh", sim + "/localizer_mesh.ply", "--poses", sim + "/poses.txt",
                    "--odas", "tcp://127.0.0.1:" + std::to_string(port), "--idle-s", "1.5"});
  });
  const bool first = Send(port, text.substr(0, middle + (next - middle) / 2));
  const bool second = Send(port, text.substr(next));
  live.join();
  ASSERT_TRUE(first && second);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("connection closed"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(std::to_string(objects - 1) + " objects used, 1 skipped"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("byte " + std::to_string(middle) + ": the stream ended inside"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(Lines(r.out).size(), 30u);  // 6 s of 200 ms windows
}

// Poses streamed over a second loopback socket, one line of them malformed: the same estimates as
// the poses' file gives (the robot stands still, so the missing pose changes nothing), the bad
// line named by its line and byte offset.
TEST(LiveCommand, PosesStreamedOverASocketGiveTheFilesEstimates) {
  const testing::TempDir dir;
  const std::string sim = Simulate(dir);
  const std::vector<std::string> common = {"--mesh", sim + "/localizer_mesh.ply", "--seed", "4"};
  std::vector<std::string> from_file = {"live", "--odas",  sim + "/observations.json", "--idle-s",
                                        "0.3",  "--poses", sim + "/poses.txt"};
  from_file.insert(from_file.end(), common.begin(), common.end());
  const CliResult expected = RunDiffloc(from_file);
  ASSERT_EQ(expected.code, 0) << expected.err;

  std::string poses = testing::ReadText(sim + "/poses.txt");
  const std::size_t cut = poses.find("\n3.000000 ") + 1;  // a malformed line before 3.0 s
  ASSERT_NE(cut, std::string::npos + 1);
  poses.insert(cut, "2.95 3.5 1.4 0.6 0 0 1\n");
  const int pose_port = FreePort(), odas_port = FreePort();
  CliResult r{};
  std::thread live([&] {
    std::vector<std::string> streamed = {
        "live", "--odas",        "tcp://127.0.0.1:" + std::to_string(odas_port), "--idle-s",
        "1.5",  "--pose-stream", "tcp://127.0.0.1:" + std::to_string(pose_port)};
    streamed.insert(streamed.end(), common.begin(), common.end());
    r = RunDiffloc(streamed);
  });
  const bool sent_poses = Send(pose_port, poses);
  const bool sent_odas = Send(odas_port, testing::ReadText(sim + "/observations.json"));
  live.join();
  ASSERT_TRUE(sent_poses && sent_odas);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, expected.out);
  EXPECT_NE(r.err.find("(byte " + std::to_string(cut) + "): expected 8 numbers"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("61 poses, 1 pose lines skipped, 0 hops in pose gaps"), std::string::npos)
      << r.err;
}

// A gap of 1.2 s in streamed poses (more than --max-pose-gap-s 0.5): every hop inside it is
// skipped and counted; every window is still written.
TEST(LiveCommand, HopsInAGapOfTheStreamedPosesAreSkipped) {
  const testing::TempDir dir;
  const std::string sim = Simulate(dir);
  std::string gapped;
  {
    std::istringstream in(testing::ReadText(sim + "/poses.txt"));
    for (std::string line; std::getline(in, line);) {
      const double t = line[0] == '#' ? -1 : std::stod(line);
      if (!(t > 2.15 && t < 3.25)) gapped += line + "\n";  // keeps 2.1 and 3.3
    }
  }
  testing::WriteText(dir / "gapped.txt", gapped);
  long long inside = 0;
  for (const nlohmann::json& hop : Lines(testing::ReadText(sim + "/observations.json"))) {
    const double t = hop["timeStamp"].get<long long>() * 0.008;  // the default 8 ms hop
    inside += t > 2.1 && t < 3.3;
  }
  ASSERT_GT(inside, 100);
  const CliResult r = RunDiffloc({"live", "--mesh", sim + "/localizer_mesh.ply", "--pose-stream",
                                  (dir / "gapped.txt").string(), "--odas",
                                  sim + "/observations.json", "--idle-s", "1"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find(std::to_string(inside) + " hops in pose gaps"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("in a gap of 1.2"), std::string::npos) << r.err;
  EXPECT_EQ(Lines(r.out).size(), 30u);
}

TEST(LiveCommand, PoseStreamConflictsAreInputErrors) {
  const testing::TempDir dir;
  testing::WriteText(dir / "m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const std::string mesh = (dir / "m.obj").string();
  for (const auto& [args, says] :
       {std::pair<std::vector<std::string>, std::string>{{"--pose-stream", "-", "--odas", "-"},
                                                         "cannot both be standard input"},
        {{"--pose-stream", "-", "--pose", "1,2,3", "--odas", "x.json"}, "exactly one of"},
        {{"--pose-stream", "p.txt", "--max-pose-gap-s", "0", "--odas", "x.json"},
         "--max-pose-gap-s"}}) {
    std::vector<std::string> argv = {"live", "--mesh", mesh};
    argv.insert(argv.end(), args.begin(), args.end());
    const CliResult r = RunDiffloc(argv);
    EXPECT_EQ(r.code, 2) << says;
    EXPECT_NE(r.err.find(says), std::string::npos) << r.err;
  }
}

// The configuration that makes odaslive stream to `live --odas tcp://HOST:PORT`.
TEST(LiveCommand, OdasConfigWritesASocketSinkForLive) {
  const CliResult r =
      RunDiffloc({"odas-config", "--array", "cube", "--ssl-socket", "10.0.0.2:9000"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("potential: { format = \"json\"; interface: { type = \"socket\"; ip = "
                       "\"10.0.0.2\"; port = 9000; }; };"),
            std::string::npos)
      << r.out;
  for (const char* bad : {"10.0.0.2", "10.0.0.2:0", "10.0.0.2:70000", ":9000", "h:9x"}) {
    const CliResult e = RunDiffloc({"odas-config", "--array", "cube", "--ssl-socket", bad});
    EXPECT_EQ(e.code, 2) << bad;
    EXPECT_NE(e.err.find("--ssl-socket"), std::string::npos) << e.err;
  }
}

}  // namespace
}  // namespace diffloc
