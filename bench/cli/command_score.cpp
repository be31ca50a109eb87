// `diffloc score`: estimates against the truth (DESIGN §8).
#include <cstdio>
#include <memory>

#include "bench/cli/command.h"
#include "bench/eval/scoring.h"

namespace diffloc {
namespace {

struct ScoreArgs {
  std::string estimates, truth;
  double window_s = 0.2;
};

int RunScore(const ScoreArgs& args, CommandIo io) {
  const Score s =
      ScoreEstimates(ReadEstimatesCsv(args.estimates), ReadTruthCsv(args.truth), args.window_s);
  char line[256];
  std::snprintf(line, sizeof line,
                "mean L2 error: %.3f m over %d windows with an estimate\n"
                "NLOS mean L2:  %.3f m over %d NLOS windows with an estimate (of %d NLOS)\n"
                "estimated:     %.1f %% of %d active windows\n",
                s.mean_l2_m, s.estimated_windows, s.mean_l2_nlos_m, s.nlos_estimated,
                s.nlos_windows, 100 * s.fraction_estimated, s.active_windows);
  io.out << line;
  return 0;
}

}  // namespace

void RegisterScoreCommand(CLI::App& app, CommandIo io, CommandAction* action) {
  auto args = std::make_shared<ScoreArgs>();
  CLI::App* sub = app.add_subcommand("score", "Score estimates.csv against truth.csv");
  sub->add_option("--estimates", args->estimates, "estimates.csv")->required();
  sub->add_option("--truth", args->truth, "truth.csv")->required();
  sub->add_option("--window", args->window_s, "Window length, s")->capture_default_str();
  sub->callback([=] { *action = [=] { return RunScore(*args, io); }; });
}

}  // namespace diffloc
