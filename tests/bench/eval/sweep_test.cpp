// The harness's sweeps: the same numbers whatever --jobs, shards that merge into the unsharded
// table byte for byte, a killed sweep that resumes with every cell once, and clear errors.
#include "bench/eval/sweep.h"

#include <gtest/gtest.h>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <sstream>
#include <thread>

#include "core/error.h"
#include "tests/test_util.h"

namespace diffloc {
namespace {

SweepSpec SmallSpec(const testing::TempDir& dir) {
  // Two short scenarios (a static and a moving source), two localizer keys and one scenario key.
  testing::WriteText(dir / "a.yaml",
                     "name: a\nduration_s: 3\nseed: 7\nroom:\n  builtin: paper\nsource:\n"
                     "  position: [3.5, 5.4, 1.2]\nrobot:\n  position: [3.5, 1.4, 0.6]\n");
  testing::WriteText(dir / "b.yaml",
                     "name: b\nduration_s: 3\nroom:\n  builtin: paper-screen\nsource:\n"
                     "  waypoints: [[1.0, 5.0, 1.2], [2.0, 5.5, 1.2]]\n  speed_mps: 0.3\n"
                     "robot:\n  position: [3.5, 1.4, 0.6]\n");
  SweepSpec spec;
  spec.scenarios = {(dir / "a.yaml").string(), (dir / "b.yaml").string()};
  spec.params = {ParseSweepParam("N_d=0,3"), ParseSweepParam("epsilon=0.1,0.2"),
                 ParseSweepParam("frontend.noise_level_db=35,45")};
  spec.seeds = 2;
  return spec;
}

int CountCells(const std::filesystem::path& dir) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir / "cells"))
    n += e.path().extension() == ".csv";
  return n;
}

TEST(Sweep, JobsShardsAndResumeGiveTheSameTable) {
  testing::TempDir dir;
  const SweepSpec spec = SmallSpec(dir);
  EXPECT_FALSE(spec.params[0].localizer == false);  // N_d: a localizer key
  EXPECT_FALSE(spec.params[2].localizer);           // a scenario key
  std::ostringstream quiet;
  SweepRunOptions one;
  const SweepSummary s1 = RunSweep(spec, one, dir / "one", quiet);
  // 2 scenarios × 2 noise levels × (2 N_d × 2 ε) × 2 seeds.
  EXPECT_EQ(s1.cells, 32);
  EXPECT_EQ(s1.ran, 32);
  EXPECT_TRUE(s1.complete);
  const std::string table = testing::ReadText(dir / "one" / "sweep.csv");
  const std::string md = testing::ReadText(dir / "one" / "sweep.md");
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 1 + 32);  // one row per cell (one N_d)
  EXPECT_EQ(md.find("per source"), std::string::npos);  // one source: no per-source column

  SweepRunOptions two;
  two.jobs = 2;
  RunSweep(spec, two, dir / "two", quiet);
  EXPECT_EQ(testing::ReadText(dir / "two" / "sweep.csv"), table);
  EXPECT_EQ(testing::ReadText(dir / "two" / "sweep.md"), md);

  // Three shards, merged.
  int sharded = 0;
  for (int i = 0; i < 3; ++i) {
    SweepRunOptions shard;
    shard.shard_index = i;
    shard.shard_count = 3;
    const SweepSummary s = RunSweep(spec, shard, dir / ("shard" + std::to_string(i)), quiet);
    EXPECT_FALSE(s.complete);
    sharded += s.cells;
  }
  EXPECT_EQ(sharded, 32);  // every cell in exactly one shard
  MergeSweeps({dir / "shard0", dir / "shard1", dir / "shard2"}, dir / "merged");
  EXPECT_EQ(testing::ReadText(dir / "merged" / "sweep.csv"), table);
  EXPECT_EQ(testing::ReadText(dir / "merged" / "sweep.md"), md);
  EXPECT_THROW(MergeSweeps({dir / "shard0", dir / "shard2"}, dir / "partial"), InputError);

  // A killed run: some cells missing, a temporary file left behind. The rerun runs exactly the
  // missing cells and gives the same table.
  int removed = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir / "one" / "cells"))
    if (removed < 5 && e.path().string().find("seed=8") != std::string::npos) {
      std::filesystem::remove(e.path());
      ++removed;
    }
  ASSERT_EQ(removed, 5);
  testing::WriteText(dir / "one" / "cells" / "a__N_d=0.csv.tmp123", "half-writ");
  const SweepSummary resumed = RunSweep(spec, one, dir / "one", quiet);
  EXPECT_EQ(resumed.ran, 5);
  EXPECT_EQ(resumed.skipped, 27);
  EXPECT_EQ(CountCells(dir / "one"), 32);
  EXPECT_EQ(testing::ReadText(dir / "one" / "sweep.csv"), table);

  // Another sweep into the same folder is refused.
  SweepSpec other = spec;
  other.seeds = 3;
  EXPECT_THROW(RunSweep(other, one, dir / "one", quiet), InputError);
}

TEST(Sweep, BadParametersNameWhatIsWrong) {
  testing::TempDir dir;
  SweepSpec spec = SmallSpec(dir);
  std::ostringstream quiet;
  auto message = [&](const SweepSpec& s) {
    return testing::InputErrorMessage([&] { RunSweep(s, {}, dir / "out", quiet); });
  };
  spec.params = {ParseSweepParam("N_d=0,-3")};
  EXPECT_NE(message(spec).find("N_d"), std::string::npos);
  spec.params = {ParseSweepParam("frontend.noise_level_dbb=3")};
  EXPECT_NE(message(spec).find("frontend.noise_level_dbb"), std::string::npos);
  spec.params = {ParseSweepParam("likelihood=max")};
  EXPECT_NE(message(spec).find("'max' is not one of product, sum"), std::string::npos);
  // Nothing was run or written for a grid with a bad value.
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "cells"));
  EXPECT_THROW(ParseSweepParam("N_d"), InputError);
  EXPECT_THROW(ParseSweepParam("N_d=1,,2"), InputError);
  EXPECT_THROW(ParseSweepParam("seed=1,2"), InputError);
  int i = 0, n = 0;
  EXPECT_THROW(ParseShard("2/2", &i, &n), InputError);
  EXPECT_THROW(ParseShard("1-2", &i, &n), InputError);
  ParseShard("1/4", &i, &n);
  EXPECT_EQ(i, 1);
  EXPECT_EQ(n, 4);
}

// The front-end axis hears each scenario through each front end, and the other scenario keys
// apply to the front end it names.
TEST(Sweep, TheFrontEndAxisHearsEachScenarioThroughEachFrontEnd) {
  testing::TempDir dir;
  testing::WriteText(dir / "a.yaml", testing::PaperRoomScene("a", 2, "3.5, 5.4, 1.2"));
  SweepSpec spec;
  spec.scenarios = {(dir / "a.yaml").string()};
  spec.params = {ParseSweepParam("frontend=geometric,srp-phat"),
                 ParseSweepParam("frontend.noise_level_db=40")};
  spec.seeds = 1;
  std::ostringstream quiet;
  const SweepSummary summary = RunSweep(spec, {}, dir / "out", quiet);
  EXPECT_EQ(summary.cells, 2);
  const std::string csv = testing::ReadText(dir / "out" / "sweep.csv");
  EXPECT_NE(csv.find("a,geometric,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("a,srp-phat,"), std::string::npos) << csv;
  spec.params = {ParseSweepParam("frontend=geometric,nope")};
  try {
    RunSweep(spec, {}, dir / "bad", quiet);
    ADD_FAILURE() << "no error for an unknown front end";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'nope' is not a front end"), std::string::npos)
        << e.what();
  }
}

// With several sources the table gains each source's cut-off error after assignment; with one
// it has no such column.
TEST(Sweep, SeveralSourcesAddEachSourcesErrorColumn) {
  testing::TempDir dir;
  testing::WriteText(dir / "two.yaml",
                     "name: two\nduration_s: 3\nroom:\n  builtin: paper\nsources:\n"
                     "  - position: [3.5, 5.4, 1.2]\n  - position: [5.0, 2.5, 1.2]\n"
                     "robot:\n  position: [3.5, 1.4, 0.6]\n");
  SweepSpec spec;
  spec.scenarios = {(dir / "two.yaml").string()};
  spec.params = {ParseSweepParam("epsilon=0.2")};
  spec.seeds = 2;
  std::ostringstream quiet;
  RunSweep(spec, {}, dir / "out", quiet);
  const std::string md = testing::ReadText(dir / "out" / "sweep.md");
  EXPECT_NE(md.find("| estimated | per source |"), std::string::npos) << md;
  // Each source's cell is a median with its IQR, as the others: "m [q1, q3] / m [q1, q3]".
  const std::size_t rows = md.find("|---|");
  ASSERT_NE(rows, std::string::npos) << md;
  const std::string first_row = md.substr(md.find("\n| ", rows) + 1);
  const std::string last_cell = first_row.substr(0, first_row.find('\n'))
                                    .substr(first_row.rfind(" | ", first_row.find('\n')));
  EXPECT_EQ(std::count(last_cell.begin(), last_cell.end(), '['), 2) << last_cell;
  EXPECT_NE(last_cell.find("] / "), std::string::npos) << last_cell;
  const std::string csv = testing::ReadText(dir / "out" / "sweep.csv");
  EXPECT_NE(csv.find(",per_source\n"), std::string::npos) << csv;
  // Two entries (error/assigned/active) in every row.
  const std::string row = csv.substr(csv.find('\n') + 1);
  EXPECT_EQ(std::count(row.begin(), row.end(), ';'), 4) << csv;  // 2 seeds × 2 methods
}

// SIGTERM in the middle of a sweep: the program finishes the cells it is running, writes nothing
// half-done and exits with 130; the rerun completes with every cell once and the table of an
// uninterrupted run. The real program is started as a child process and killed.
TEST(Sweep, SigtermLeavesWholeFilesAndTheRerunResumes) {
  testing::TempDir dir;
  testing::WriteText(dir / "a.yaml",
                     testing::PaperRoomScene("a", 4, "3.5, 5.4, 1.2", "frontend: srp-phat\n"));
  const std::string out = (dir / "killed").string(), yaml = (dir / "a.yaml").string();
  std::vector<std::string> args{
      DIFFLOC_BINARY, "sweep", yaml,    "--param", "epsilon=0.1,0.2", "--seeds", "6",
      "--jobs",       "2",     "--out", out};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t child = 0;
  ASSERT_EQ(posix_spawn(&child, DIFFLOC_BINARY, nullptr, nullptr, argv.data(), environ), 0);
  // Wait for the first cells, then interrupt.
  const auto cells = std::filesystem::path(out) / "cells";
  for (int k = 0; k < 600; ++k) {
    if (std::filesystem::exists(cells) && CountCells(out) >= 2) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(child, SIGTERM);
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  const int done = CountCells(out);
  std::printf("interrupted after %d of 12 cells\n", done);
  if (done < 12) {
    EXPECT_EQ(WEXITSTATUS(status), 130);
    EXPECT_FALSE(std::filesystem::exists(std::filesystem::path(out) / "sweep.csv"));
  }
  for (const auto& e : std::filesystem::directory_iterator(cells)) {
    EXPECT_EQ(e.path().extension(), ".csv") << e.path();  // no temporary file left
    const std::string text = testing::ReadText(e.path());
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 3) << e.path();  // header + 2 methods
  }
  std::ostringstream quiet;
  SweepSpec spec;
  spec.scenarios = {yaml};
  spec.params = {ParseSweepParam("epsilon=0.1,0.2")};
  spec.seeds = 6;
  const SweepSummary rerun = RunSweep(spec, {}, out, quiet);
  EXPECT_EQ(rerun.skipped, done);
  EXPECT_EQ(rerun.ran, 12 - done);
  EXPECT_TRUE(rerun.complete);
  RunSweep(spec, {}, dir / "whole", quiet);
  EXPECT_EQ(testing::ReadText(std::filesystem::path(out) / "sweep.csv"),
            testing::ReadText(dir / "whole" / "sweep.csv"));
}

}  // namespace
}  // namespace diffloc
