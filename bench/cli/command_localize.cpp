// `diffloc localize`: the localizer on a robot's inputs — mesh, ODAS output, poses (DESIGN §9).
#include <memory>
#include <optional>

#include <map>

#include "bench/cli/command.h"
#include "bench/cli/localize_answer.h"
#include "bench/cli/localizer_inputs.h"
#include "bench/cli/mesh_source.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/localizer.h"
#include "core/mesh_loader.h"
#include "scenarios/localizer_params.h"

namespace diffloc {
namespace {

struct LocalizeArgs {
  LocalizerInputArgs inputs;
  std::string observations, out;
  bool json = false;
};

int RunLocalize(const LocalizeArgs& args, CommandIo io) {
  const LocalizerInputs in = LoadLocalizerInputs(args.inputs, io.err);
  const LocalizerOptions& options = in.options;
  const Trajectory& poses = in.poses;
  const Mesh& mesh = in.mesh;
  const std::vector<OdasHop> hops = ReadOdasSsl(args.observations, in.odas);
  Localizer localizer(mesh, options);
  const std::vector<WindowEstimate> estimates = localizer.Run(hops, poses);
  int converged = 0, heard = 0;
  long long cut = 0;
  for (const WindowEstimate& e : estimates) {
    converged += e.converged;
    heard += e.has_observations;
    cut += e.counts.cut;
  }
  if (cut > 0)
    io.err << "diffloc: note: the ray cap (max_rays = " << options.tracer.max_rays
           << " per window) refused " << cut << " rays in all; see rays_cut in the estimates\n";
  const auto summarize = [&](const std::vector<WindowEstimate>& rows) {
    return SummarizeLocalization(
        rows, hops, poses, options.tracer.N_d, localizer.tracer().wedges().size(),
        options.filter.convergence == Convergence::kAxis ? options.filter.sigma_axis : 0.0);
  };
  const LocalizeAnswer answer = summarize(estimates);
  // With several tracks (max_sources > 1), one answer per track from its own rows.
  std::map<int, std::vector<WindowEstimate>> by_track;
  for (const WindowEstimate& e : estimates)
    if (e.converged) by_track[e.source_id].push_back(e);
  const bool tracks = by_track.size() > 1;
  // With --json the answer object is what standard output holds (the estimates need --out).
  std::ostream& report = args.json ? io.err : io.out;
  report << estimates.size() << " windows of " << options.window_s * 1000 << " ms, " << heard
         << " with sound, " << converged << " estimates"
         << (answer.held ? " (" + std::to_string(answer.held) + " of them held through silence)"
                         : "")
         << " (N_d = " << options.tracer.N_d << ", " << localizer.tracer().wedges().size()
         << " wedges)\n";
  const std::string csv = EstimatesToCsv(estimates);
  if (args.json) {
    if (args.out.empty()) throw InputError("--json needs --out FILE for the estimates");
    WriteFileAtomically(args.out, csv);
    if (!tracks) {
      io.out << AnswerJson(answer).dump() << "\n";
      return 0;
    }
    nlohmann::ordered_json all;
    for (const auto& [id, rows] : by_track) {
      nlohmann::ordered_json one = AnswerJson(summarize(rows));
      one["track"] = id;
      all["tracks"].push_back(one);
    }
    io.out << all.dump() << "\n";
    return 0;
  }
  if (WriteOutput(io, args.out, csv)) io.out << "wrote " << args.out << "\n";
  // The answer comes last, where a person looks; on standard error when the estimates took
  // standard output.
  std::ostream& answer_out = args.out.empty() ? io.err : io.out;
  if (!tracks) answer_out << AnswerText(answer);
  for (const auto& [id, rows] : by_track)
    if (tracks) answer_out << "track " << id << ": " << AnswerText(summarize(rows));
  return 0;
}

}  // namespace

void AddLocalizeCommand(CLI::App* sub, CommandIo io, CommandAction* action) {
  const auto args = BindCommand<LocalizeArgs>(sub, io, action, RunLocalize);
  AddLocalizerInputOptions(sub, &args->inputs);
  sub->add_option("--observations", args->observations, "ODAS SSL JSON")->required();
  sub->add_option("--out", args->out, "Write estimates.csv here (default: standard output)");
  sub->add_flag("--json", args->json,
                "Print the answer as one JSON object (position, spread or track, counts, or the "
                "hint when there is none); needs --out");
}

}  // namespace diffloc
