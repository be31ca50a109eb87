#include "bench/cli/cli.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <vector>

#include "core/csv.h"
#include "core/odas_reader.h"
#include "core/text_file.h"
#include "sim/mic_array.h"
#include "sim/wav_writer.h"
#include "tests/bench/cli/cli_test_util.h"
#include "tests/test_util.h"

namespace diffloc {
namespace {

using testing::CliResult;
using testing::RunDiffloc;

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
  const testing::BadInputCases cases = {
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
  testing::ExpectExitTwoNaming(cases);
}

TEST(Cli, SimulateWritesTheRobotsInputs) {
  testing::TempDir dir;
  testing::WriteText(dir / "short.yaml", testing::PaperRoomScene("short", 2, "3.5, 5.4, 1.2"));
  const std::string out = (dir / "out").string();
  const CliResult r = RunDiffloc({"simulate", (dir / "short.yaml").string(), "--out", out});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("250 hops"), std::string::npos) << r.out;
  for (const char* f :
       {"observations.json", "poses.txt", "truth.csv", "localizer_mesh.ply", "scenario.yaml"})
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / f)) << f;
}

TEST(Cli, PathsJsonForAPairInThePaperRoom) {
  testing::TempDir dir;
  const std::string path = (dir / "paths.json").string();
  const CliResult r = RunDiffloc({"paths", "--room", "paper", "--source", "3.5,5.4,1.2",
                                  "--receiver", "3.5,1.4,0.6", "--out", path});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto json = nlohmann::json::parse(testing::ReadText(path));
  EXPECT_EQ(json["bands_hz"].size(), 8u);
  ASSERT_GT(json["paths"].size(), 50u);
  const auto& first = json["paths"][0];  // sorted by delay: a two-edge path around a side
  EXPECT_EQ(first["kind"], "diffraction");
  EXPECT_EQ(first["gain_db"].size(), 8u);
  EXPECT_EQ(first["points"].size(), 4u);
  // With --max-order 1 only the ceiling and the two side walls remain: the direct path and the
  // floor, front-wall and back-wall reflections all cross the box.
  const CliResult r1 = RunDiffloc({"paths", "--room", "paper", "--source", "3.5,5.4,1.2",
                                   "--receiver", "3.5,1.4,0.6", "--max-order", "1"});
  EXPECT_EQ(r1.code, 0);
  EXPECT_NE(r1.out.find("3 paths"), std::string::npos) << r1.out;
  const CliResult s = RunDiffloc({"paths", "--scenario", "moving-clap", "--time", "40"});
  EXPECT_EQ(s.code, 0) << s.err;
}

TEST(Cli, BadScenariosExitTwo) {
  testing::TempDir dir;
  testing::WriteText(dir / "bad.yaml", "room:\n  builtin: paper\n  colour: red\n");
  const testing::BadInputCases cases = {
      {{"simulate", (dir / "bad.yaml").string(), "--out", (dir / "o").string()},
       "bad.yaml:3: room.colour: unknown key"},
      {{"simulate", "no-such-scenario", "--out", (dir / "o").string()}, "no-such-scenario"},
      {{"simulate", "static-clap-nlos"}, "--out"},
      {{"paths", "--scenario", "static-clap-nlos", "--time", "99"}, "--time"},
      {{"paths", "--room", "paper", "--source", "1,1"}, "--receiver"},
      {{"paths", "--room", "paper", "--source", "1,1,1", "--receiver", "2,2,nan"}, "--receiver"},
      {{"paths", "--room", "paper", "--source", "1,1,1", "--receiver", "2,2,1", "--max-order",
        "-1"},
       "max_order"},
  };
  testing::ExpectExitTwoNaming(cases);
}

TEST(Cli, SimulateLocalizeScoreEndToEnd) {
  testing::TempDir dir;
  testing::WriteText(dir / "s.yaml", testing::PaperRoomScene("s", 4, "1.0, 5.4, 1.2"));
  const std::string out = (dir / "sim").string();
  ASSERT_EQ(RunDiffloc({"simulate", (dir / "s.yaml").string(), "--out", out}).code, 0);
  const std::string est = (dir / "est.csv").string();
  const CliResult loc = RunDiffloc({"localize", "--mesh", out + "/localizer_mesh.ply",
                                    "--observations", out + "/observations.json", "--poses",
                                    out + "/poses.txt", "--nd", "5", "--out", est});
  ASSERT_EQ(loc.code, 0) << loc.err;
  EXPECT_NE(loc.out.find("20 windows"), std::string::npos) << loc.out;
  const std::string csv = testing::ReadText(est);
  EXPECT_EQ(csv.rfind("t,x,y,z,converged,gv,axis_m,ess,n_direct,n_reflection,n_diffraction,"
                      "trace_ms,filter_ms,rays_cut,source\n",
                      0),
            0u);
  const CliResult score = RunDiffloc({"score", "--estimates", est, "--truth", out + "/truth.csv"});
  ASSERT_EQ(score.code, 0) << score.err;
  EXPECT_NE(score.out.find("mean L2 error"), std::string::npos);
  // The estimates of the layout before axis_m, ess and rays_cut are still scored alike.
  {
    std::string old =
        "t,x,y,z,converged,gv,n_direct,n_reflection,n_diffraction,trace_ms,filter_ms\n";
    std::istringstream rows(csv);
    std::string line;
    std::getline(rows, line);
    while (std::getline(rows, line)) {
      const std::vector<std::string> f = SplitFields(line);
      ASSERT_EQ(f.size(), 15u) << line;
      old += f[0] + "," + f[1] + "," + f[2] + "," + f[3] + "," + f[4] + "," + f[5] + "," + f[8] +
             "," + f[9] + "," + f[10] + "," + f[11] + "," + f[12] + "\n";
    }
    testing::WriteText(dir / "old.csv", old);
    const CliResult old_score = RunDiffloc(
        {"score", "--estimates", (dir / "old.csv").string(), "--truth", out + "/truth.csv"});
    ASSERT_EQ(old_score.code, 0) << old_score.err;
    EXPECT_EQ(old_score.out, score.out);
  }
  // Presets from the command line and the parameter file; a key beside a preset overrides it.
  testing::WriteText(dir / "paper.yaml", "preset: paper\nconvergence: axis\n");
  for (const std::vector<std::string>& extra : {std::vector<std::string>{"--preset", "paper"},
                                                {"--preset", "diffloc"},
                                                {"--params", (dir / "paper.yaml").string()}}) {
    std::vector<std::string> args{"localize",
                                  "--mesh",
                                  out + "/localizer_mesh.ply",
                                  "--observations",
                                  out + "/observations.json",
                                  "--poses",
                                  out + "/poses.txt"};
    args.insert(args.end(), extra.begin(), extra.end());
    const CliResult r = RunDiffloc(args);
    EXPECT_EQ(r.code, 0) << r.err;
  }
  // A fixed pose instead of a trajectory works too.
  EXPECT_EQ(RunDiffloc({"localize", "--mesh", out + "/localizer_mesh.ply", "--observations",
                        out + "/observations.json", "--pose", "3.5,1.4,0.6"})
                .code,
            0);
  // Bad inputs: exit 2 with the file named.
  testing::WriteText(dir / "trunc.json", "{\"timeStamp\": 1, \"src\": [");
  testing::WriteText(dir / "short_poses.txt", "0 3.5 1.4 0.6 0 0 0 1\n0.5 3.5 1.4 0.6 0 0 0 1\n");
  testing::WriteText(dir / "params.yaml", "N_d: -2\n");
  testing::WriteText(dir / "params2.yaml", "sigma_q: 1\n");
  testing::WriteText(dir / "params3.yaml", "preset: fast\n");
  testing::WriteText(dir / "params4.yaml", "likelihood: max\n");
  const testing::BadInputCases bad = {
      {{"localize", "--mesh", out + "/localizer_mesh.ply", "--observations",
        (dir / "trunc.json").string(), "--pose", "1,1,1"},
       "truncated"},
      {{"localize", "--mesh", out + "/localizer_mesh.ply", "--observations",
        out + "/observations.json", "--poses", (dir / "short_poses.txt").string()},
       "do not cover"},
      {{"localize", "--mesh", out + "/localizer_mesh.ply", "--observations",
        out + "/observations.json", "--pose", "1,1,1", "--params", (dir / "params.yaml").string()},
       "N_d"},
      {{"localize", "--mesh", out + "/localizer_mesh.ply", "--observations",
        out + "/observations.json", "--pose", "1,1,1", "--params", (dir / "params2.yaml").string()},
       "params2.yaml:1: sigma_q: unknown key"},
      {{"localize", "--mesh", out + "/localizer_mesh.ply", "--observations",
        out + "/observations.json", "--pose", "1,1,1", "--nd", "-1"},
       "N_d"},
      {{"localize", "--mesh", out + "/localizer_mesh.ply", "--observations",
        out + "/observations.json", "--pose", "1,1,1", "--preset", "fast"},
       "--preset: 'fast' is not a preset (one of paper, diffloc)"},
      {{"localize", "--mesh", out + "/localizer_mesh.ply", "--observations",
        out + "/observations.json", "--pose", "1,1,1", "--params", (dir / "params3.yaml").string()},
       "params3.yaml:1: preset: 'fast' is not one of paper, diffloc"},
      {{"localize", "--mesh", out + "/localizer_mesh.ply", "--observations",
        out + "/observations.json", "--pose", "1,1,1", "--params", (dir / "params4.yaml").string()},
       "params4.yaml:1: likelihood: 'max' is not one of product, sum"},
      {{"localize", "--mesh", out + "/localizer_mesh.ply", "--observations",
        out + "/observations.json"},
       "--poses"},
      {{"score", "--estimates", out + "/truth.csv", "--truth", out + "/truth.csv"},
       "expected the header"},
  };
  testing::ExpectExitTwoNaming(bad);
}

TEST(Cli, BenchWritesTheSuiteResults) {
  testing::TempDir dir;
  testing::WriteText(dir / "tiny.yaml", testing::PaperRoomScene("tiny", 3, "3.5, 5.4, 1.2"));
  const std::string out = (dir / "results").string();
  const std::vector<std::string> args{"bench",
                                      "--scenarios",
                                      (dir / "tiny.yaml").string(),
                                      "--seeds",
                                      "3",
                                      "--nd-sweep",
                                      "tiny",
                                      "--nd-max",
                                      "2",
                                      "--out",
                                      out};
  // A README without the generated section's markers is refused before anything runs.
  testing::WriteText(dir / "README.md", "# R\n");
  std::vector<std::string> bad = args;
  bad.insert(bad.end(), {"--readme", (dir / "README.md").string()});
  EXPECT_EQ(RunDiffloc(bad).code, 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "results"));
  std::vector<std::string> one_job = args, two_jobs = args;
  one_job.insert(one_job.end(), {"--jobs", "1"});
  two_jobs.insert(two_jobs.end(), {"--jobs", "2"});
  const CliResult r = RunDiffloc(one_job);
  ASSERT_EQ(r.code, 0) << r.err;
  const char* files[] = {"paper_suite.md",      "paper_suite.csv",
                         "paper_suite.json",    "paper_suite_seeds.csv",
                         "paper_table.md",      "nd_sweep.md",
                         "nd_sweep.csv",        "nd_sweep_seeds.csv",
                         "nd_sweep_timing.csv", "paper_suite_onsets_seeds.csv",
                         "readme_table.md"};
  std::map<std::string, std::string> first;
  for (const char* f : files) {
    EXPECT_TRUE(std::filesystem::exists(dir / "results" / f)) << f;
    first[f] = testing::ReadText(dir / "results" / f);
  }
  const auto json = nlohmann::json::parse(first["paper_suite.json"]);
  ASSERT_EQ(json.size(), 4u);  // both presets × RA-SSL, DA-SSL
  EXPECT_EQ(json[0]["preset"], "paper");
  EXPECT_EQ(json[0]["method"], "RA-SSL");
  EXPECT_EQ(json[0]["frontend"], "geometric");  // the kind by name, not the enum's number
  EXPECT_EQ(json[3]["preset"], "diffloc");
  EXPECT_EQ(json[3]["method"], "DA-SSL");
  EXPECT_EQ(json[0]["seeds"], 3);
  EXPECT_EQ(json[0]["mean_rays"]["diffraction"], 0.0);
  // Per-seed rows: 3 seeds × 4 methods; the N_d sweep: 3 seeds × 2 presets × N_d 0..2.
  const std::string& seeds = first["paper_suite_seeds.csv"];
  EXPECT_EQ(std::count(seeds.begin(), seeds.end(), '\n'), 1 + 12);
  // No onset front end here: the onsets' per-seed file is its header alone.
  const std::string& onsets = first["paper_suite_onsets_seeds.csv"];
  EXPECT_EQ(onsets.rfind("scenario,seed,onsets,", 0), 0u) << onsets;
  EXPECT_EQ(std::count(onsets.begin(), onsets.end(), '\n'), 1);
  const std::string& sweep = first["nd_sweep_seeds.csv"];
  EXPECT_EQ(std::count(sweep.begin(), sweep.end(), '\n'), 1 + 18);
  // Rerun, on two threads: identical numbers (the timing file aside).
  ASSERT_EQ(RunDiffloc(two_jobs).code, 0);
  for (const char* f : files) {
    if (std::string(f) != "nd_sweep_timing.csv") {
      EXPECT_EQ(testing::ReadText(dir / "results" / f), first[f]) << f;
    }
  }
}

TEST(Cli, HelpExitsZero) {
  const CliResult r = RunDiffloc({"--help"});
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("wedges"), std::string::npos);
}

// `doa` on a 48 kHz recording of claps from one direction (integer-sample delays per microphone
// at 48 kHz: 7 mm of path): resampled to 16 kHz, the hops' strongest direction and each onset's
// first arrival point at it; bad recordings and arrays exit 2.
TEST(Cli, DoaOnARecordingFindsTheClapsDirection) {
  const MicArray array = MicArray::Cube(0.3);
  const Vec3 from = Vec3(0.5, 0.8, 0.3).normalized();
  const int fs = 48000;
  const Channels channels = testing::TwoClapRecording(array, from, fs);
  const testing::TempDir dir;
  WriteMultichannelWav(dir / "rec.wav", channels, fs);
  const CliResult r = RunDiffloc({"doa", "--audio", (dir / "rec.wav").string(), "--array", "cube",
                                  "--onset", "--out", (dir / "obs.json").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("resampled to 16000 Hz"), std::string::npos) << r.err;
  const std::vector<OdasHop> hops = ParseOdasSsl(ReadTextFile(dir / "obs.json"), "obs.json");
  int onsets = 0, loud = 0;
  for (const OdasHop& h : hops) {
    if (h.directions.empty()) continue;
    const bool onset = h.directions.front().delay_ms.has_value();
    const double angle =
        std::acos(std::clamp(h.directions.front().direction.dot(from), -1.0, 1.0)) * 180 / M_PI;
    if (onset) {
      ++onsets;
      EXPECT_LT(angle, 4.0) << "onset at hop " << h.time_stamp;
    } else if (h.directions.front().energy > 0.5) {
      ++loud;
      EXPECT_LT(angle, 4.0) << "hop " << h.time_stamp;
    }
  }
  EXPECT_EQ(onsets, 2);
  EXPECT_GE(loud, 4);
  // Bad input: channel count, silence, the array options.
  WriteMultichannelWav(dir / "two.wav", Channels(2, std::vector<double>(16000, 0.1)), 16000);
  WriteMultichannelWav(dir / "quiet.wav", Channels(8, std::vector<double>(16000, 0.0)), 16000);
  testing::ExpectExitTwoNaming(testing::BadInputCases{
      {{"doa", "--audio", (dir / "two.wav").string(), "--array", "cube"},
       "2 channels, but the array has 8 microphones"},
      {{"doa", "--audio", (dir / "quiet.wav").string(), "--array", "cube"}, "silent"},
      {{"doa", "--audio", (dir / "rec.wav").string()}, "exactly one of --array"},
      {{"doa", "--audio", (dir / "rec.wav").string(), "--array", "cube:9"}, "[0.02, 5]"},
      {{"doa", "--audio", (dir / "missing.wav").string(), "--array", "cube"}, "no such file"},
      {{"doa", "--audio", (dir / "rec.wav").string(), "--array", "cube", "--temperature-c", "80"},
       "--temperature-c"}});
}

// Issue 11's known answer: `doa` on the audio.wav that `simulate` wrote (the signal-level front
// end with onsets, 3 s of the paper room's claps) reproduces simulate's observations.json byte
// for byte; at another air temperature (another speed of sound) it does not.
TEST(Cli, DoaOnSimulatesAudioReproducesItsObservationsExactly) {
  const testing::TempDir dir;
  testing::WriteText(dir / "srp.yaml", testing::PaperRoomScene("srp", 3, "3.5, 5.4, 1.2",
                                                               "frontend:\n  kind: onset\n"));
  const std::string out = (dir / "out").string();
  const CliResult sim = RunDiffloc({"simulate", (dir / "srp.yaml").string(), "--out", out});
  ASSERT_EQ(sim.code, 0) << sim.err;
  const CliResult doa = RunDiffloc({"doa", "--audio", out + "/audio.wav", "--array", "cube",
                                    "--onset", "--out", (dir / "doa.json").string()});
  ASSERT_EQ(doa.code, 0) << doa.err;
  EXPECT_NE(doa.err.find("onsets with"), std::string::npos) << doa.err;
  const std::string simulated = testing::ReadText(out + "/observations.json");
  EXPECT_GT(simulated.size(), 10000u);
  EXPECT_TRUE(testing::ReadText(dir / "doa.json") == simulated);
  const CliResult warm =
      RunDiffloc({"doa", "--audio", out + "/audio.wav", "--array", "cube", "--onset",
                  "--temperature-c", "30", "--out", (dir / "warm.json").string()});
  ASSERT_EQ(warm.code, 0) << warm.err;
  EXPECT_FALSE(testing::ReadText(dir / "warm.json") == simulated);
}

// The configuration for the 0.3 m cube equals the committed reference, regenerated with
// `build/release/bench/diffloc odas-config --array cube > tests/data/odas_cube_0.3.cfg`; a mics
// file gives its positions in channel order. The reference is one the real odaslive runs
// (scripts/odas_check.sh: introlab/odas bcb8454 on static-clap-nlos-srp's audio). odaslive refuses
// a sink whose interface is a blackhole unless its format is "undefined" (src/sink/snk_*.c) — the
// first version of this file said "json" there and odaslive exited at once.
TEST(Cli, OdasConfigMatchesTheReference) {
  const CliResult r = RunDiffloc({"odas-config", "--array", "cube"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, ReadTextFile(std::filesystem::path(DIFFLOC_SOURCE_DIR) / "tests" / "data" /
                                "odas_cube_0.3.cfg"));
  for (std::size_t at = r.out.find("type = \"blackhole\""); at != std::string::npos;
       at = r.out.find("type = \"blackhole\"", at + 1)) {
    const std::size_t line = r.out.rfind('\n', at) + 1;
    const std::string sink = r.out.substr(line, r.out.find('\n', at) - line);
    const bool hops_sink = sink.find("nBits") != std::string::npos;  // sss: format implied
    EXPECT_TRUE(hops_sink || sink.find("format = \"undefined\"") != std::string::npos) << sink;
  }
  EXPECT_NE(r.out.find("potential: { format = \"json\"; interface: { type = \"file\"; path = "
                       "\"ssl.json\"; }; };"),
            std::string::npos);
  const testing::TempDir dir;
  testing::WriteText(dir / "mics.yaml",
                     "microphones: [[0.1, 0, 0], [-0.1, 0, 0], [0, 0.1, 0.05]]\n");
  const CliResult m = RunDiffloc({"odas-config", "--mics", (dir / "mics.yaml").string()});
  ASSERT_EQ(m.code, 0) << m.err;
  EXPECT_NE(m.out.find("nChannels = 3;"), std::string::npos);
  EXPECT_NE(m.out.find("mu = ( +0.0000, +0.1000, +0.0500 )"), std::string::npos) << m.out;
  EXPECT_NE(m.out.find("nPots = 4;"), std::string::npos);
  testing::WriteText(dir / "bad.yaml", "microphones: [[0, 0, 0]]\nextra: 1\n");
  const CliResult bad = RunDiffloc({"odas-config", "--mics", (dir / "bad.yaml").string()});
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("bad.yaml"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace diffloc
