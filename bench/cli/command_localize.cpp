// `diffloc localize`: the localizer on a robot's inputs — mesh, ODAS output, poses (DESIGN §9).
#include <memory>
#include <optional>

#include "bench/cli/command.h"
#include "bench/cli/localize_answer.h"
#include "bench/cli/mesh_source.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/localizer.h"
#include "core/mesh_loader.h"
#include "scenarios/localizer_params.h"

namespace diffloc {
namespace {

struct LocalizeArgs {
  std::string mesh, observations, poses, pose, params, out;
  std::optional<std::string> preset;
  std::optional<int> N_d;
  std::optional<double> hop_s;
  std::optional<std::uint64_t> seed;
  double scale = 1.0;
  std::string up = "z";
  bool json = false;
};

int RunLocalize(const LocalizeArgs& args, CommandIo io) {
  if (args.poses.empty() == args.pose.empty())
    throw InputError("give exactly one of --poses FILE and --pose x,y,z[,qx,qy,qz,qw]");
  LocalizerOptions options;
  OdasReadOptions odas;
  std::optional<Preset> preset;
  if (args.preset) preset = PresetFromName(*args.preset, "--preset");
  if (!args.params.empty()) {
    LoadLocalizerParams(args.params, &options, &odas, preset);
  } else if (preset) {
    ApplyPreset(*preset, &options);
  }
  if (args.N_d) options.tracer.N_d = *args.N_d;
  if (args.hop_s) odas.hop_s = *args.hop_s;
  if (args.seed) options.seed = *args.seed;
  std::string why;
  if (!options.IsValid(&why)) throw InputError("--nd/--params: " + why);
  if (!odas.IsValid(&why)) throw InputError("--hop: " + why);

  TumReadSummary tum;
  const Trajectory poses = args.poses.empty() ? Trajectory::Fixed(ParsePose(args.pose, "--pose"))
                                              : ReadTumTrajectory(args.poses, &tum);
  if (tum.normalised_quaternions > 0)
    io.err << "diffloc: note: " << args.poses << ": normalised " << tum.normalised_quaternions
           << " non-unit quaternion(s)\n";
  const std::vector<OdasHop> hops = ReadOdasSsl(args.observations, odas);
  MeshLoadOptions mesh_options;
  mesh_options.scale = args.scale;
  mesh_options.up_axis = args.up == "y" ? UpAxis::kY : UpAxis::kZ;
  mesh_options.orientation.interior_point =
      poses.At(poses.IsFixed() ? 0.0 : poses.Begin()).position;
  const Mesh mesh = LoadMesh(args.mesh, mesh_options);
  io.err << MeshUnitsNote(mesh, args.mesh, /*fail_when_unusable=*/true);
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
  const LocalizeAnswer answer = SummarizeLocalization(
      estimates, hops, poses, options.tracer.N_d, localizer.tracer().wedges().size(),
      options.filter.convergence == Convergence::kAxis ? options.filter.sigma_axis : 0.0);
  // With --json the answer object is what standard output holds (the estimates need --out).
  std::ostream& report = args.json ? io.err : io.out;
  report << estimates.size() << " windows of " << options.window_s * 1000 << " ms, " << heard
         << " with sound, " << converged << " estimates (N_d = " << options.tracer.N_d << ", "
         << localizer.tracer().wedges().size() << " wedges)\n";
  const std::string csv = EstimatesToCsv(estimates);
  if (args.json) {
    if (args.out.empty()) throw InputError("--json needs --out FILE for the estimates");
    WriteFileAtomically(args.out, csv);
    io.out << AnswerJson(answer).dump() << "\n";
    return 0;
  }
  if (WriteOutput(io, args.out, csv)) io.out << "wrote " << args.out << "\n";
  // The answer comes last, where a person looks; on standard error when the estimates took
  // standard output.
  (args.out.empty() ? io.err : io.out) << AnswerText(answer);
  return 0;
}

}  // namespace

void RegisterLocalizeCommand(CLI::App& app, CommandIo io, CommandAction* action) {
  auto args = std::make_shared<LocalizeArgs>();
  CLI::App* sub =
      app.add_subcommand("localize", "Localize a source from a mesh, ODAS output and poses");
  sub->add_option("--mesh", args->mesh, "The robot's mesh of the room")->required();
  sub->add_option("--observations", args->observations, "ODAS SSL JSON")->required();
  sub->add_option("--poses", args->poses, "TUM trajectory of the array");
  sub->add_option("--pose", args->pose, "A fixed array pose x,y,z[,qx,qy,qz,qw]");
  sub->add_option("--params", args->params, "Localizer parameters (YAML)");
  sub->add_option("--preset", args->preset,
                  "paper (sum + det, as published) or diffloc (product + axis, the default)");
  sub->add_option("--nd", args->N_d, "N_d, diffraction rays per diffraction (0 = RA-SSL)");
  sub->add_option("--hop", args->hop_s, "ODAS hop length, s");
  sub->add_option("--seed", args->seed, "Particle filter seed");
  sub->add_option("--scale", args->scale, "Scale of the mesh file's coordinates")
      ->capture_default_str();
  sub->add_option("--up", args->up, "The mesh file's up axis")
      ->check(CLI::IsMember({"z", "y"}))
      ->capture_default_str();
  sub->add_option("--out", args->out, "Write estimates.csv here (default: standard output)");
  sub->add_flag("--json", args->json,
                "Print the answer as one JSON object (position, spread or track, counts, or the "
                "hint when there is none); needs --out");
  sub->callback([=] { *action = [=] { return RunLocalize(*args, io); }; });
}

}  // namespace diffloc
