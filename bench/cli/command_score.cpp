// `diffloc score`: estimates against the truth (DESIGN §8).
#include <cstdio>
#include <memory>

#include "bench/cli/command.h"
#include "bench/eval/scoring.h"
#include "core/statistics.h"

namespace diffloc {
namespace {

struct ScoreArgs {
  std::string estimates, truth;
  double window_s = 0.2;
  double cutoff_m = kDefaultCutoffM;
};

int RunScore(const ScoreArgs& args, CommandIo io) {
  CheckCutoff(args.cutoff_m);
  const Score s = ScoreEstimates(ReadEstimatesCsv(args.estimates), ReadTruthCsv(args.truth),
                                 args.window_s, args.cutoff_m);
  if (s.active_windows == 0) {
    io.out << "no window with sound: nothing to score (" << s.windows << " windows in "
           << args.estimates << "; is " << args.truth << " the truth of the same run?)\n";
    return 0;
  }
  const std::string c = FormatNumber(s.cutoff_m, "%.3g");
  const bool several = s.per_source.size() > 1;
  io.out << "cut-off error: " << FormatNumber(s.cutoff_error_m, "%.3f") << " m over "
         << s.active_windows << " windows with sound (c = " << c
         << " m: a window without an estimate, or further off, counts " << c << " m"
         << (several ? "; with several sources each window's OSPA, order 1" : "") << ")\n";
  for (std::size_t k = 0; several && k < s.per_source.size(); ++k) {
    const Score::PerSource& p = s.per_source[k];
    io.out << "source " << k << ":      "
           << (p.active_windows ? FormatNumber(p.cutoff_error_m, "%.3f") + " m" : "never sounds")
           << " after each window's optimal assignment, assigned in " << p.assigned_windows
           << " of its " << p.active_windows << " windows with sound\n";
  }
  if (s.estimated_windows == 0) {
    io.out << "mean L2 error: no estimate in any of the " << s.active_windows
           << " windows with sound\n";
  } else {
    io.out << "mean L2 error: " << FormatNumber(s.mean_l2_m, "%.3f") << " m over "
           << s.estimated_windows << " windows with an estimate\n";
  }
  if (s.nlos_windows > 0)
    io.out << "NLOS mean L2:  "
           << (s.nlos_estimated ? FormatNumber(s.mean_l2_nlos_m, "%.3f") + " m" : "no estimate")
           << " over " << s.nlos_estimated << " NLOS windows with an estimate (of "
           << s.nlos_windows << " NLOS)\n";
  io.out << "estimated:     " << FormatNumber(100 * s.fraction_estimated, "%.1f") << " % of "
         << s.active_windows << " active windows\n";
  return 0;
}

}  // namespace

void AddScoreCommand(CLI::App* sub, CommandIo io, CommandAction* action) {
  const auto args = BindCommand<ScoreArgs>(sub, io, action, RunScore);
  sub->add_option("--estimates", args->estimates, "estimates.csv")->required();
  sub->add_option("--truth", args->truth, "truth.csv")->required();
  sub->add_option("--window", args->window_s, "Window length, s")->capture_default_str();
  sub->add_option("--cutoff-m", args->cutoff_m,
                  "The cut-off error's c, m: an estimate further off, or none, counts c")
      ->capture_default_str();
}

}  // namespace diffloc
