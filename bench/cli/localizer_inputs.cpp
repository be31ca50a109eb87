#include "bench/cli/localizer_inputs.h"

#include "bench/cli/mesh_source.h"
#include "core/error.h"
#include "core/mesh_loader.h"
#include "scenarios/localizer_params.h"
#include "scenarios/localizer_preset.h"

namespace diffloc {

void AddLocalizerInputOptions(CLI::App* sub, LocalizerInputArgs* args) {
  sub->add_option("--mesh", args->mesh, "The robot's mesh of the room")->required();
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
}

void LoadLocalizerSettings(const LocalizerInputArgs& args, LocalizerOptions* options,
                           OdasReadOptions* odas) {
  std::optional<Preset> preset;
  if (args.preset) preset = PresetFromName(*args.preset, "--preset");
  if (!args.params.empty()) {
    LoadLocalizerParams(args.params, options, odas, preset);
  } else if (preset) {
    ApplyPreset(*preset, options);
  }
  if (args.N_d) options->tracer.N_d = *args.N_d;
  if (args.hop_s) odas->hop_s = *args.hop_s;
  if (args.seed) options->seed = *args.seed;
  std::string why;
  if (!options->IsValid(&why)) throw InputError("--nd/--params: " + why);
  if (!odas->IsValid(&why)) throw InputError("--hop: " + why);
}

Mesh LoadLocalizerMesh(const LocalizerInputArgs& args, const Vec3& first_position,
                       std::ostream& notes) {
  MeshLoadOptions mesh_options;
  mesh_options.scale = args.scale;
  mesh_options.up_axis = args.up == "y" ? UpAxis::kY : UpAxis::kZ;
  mesh_options.orientation.interior_point = first_position;
  Mesh mesh = LoadMesh(args.mesh, mesh_options);
  notes << MeshUnitsNote(mesh, args.mesh, /*fail_when_unusable=*/true);
  return mesh;
}

LocalizerInputs LoadLocalizerInputs(const LocalizerInputArgs& args, std::ostream& notes) {
  if (args.poses.empty() == args.pose.empty())
    throw InputError("give exactly one of --poses FILE and --pose x,y,z[,qx,qy,qz,qw]");
  LocalizerInputs in;
  LoadLocalizerSettings(args, &in.options, &in.odas);
  TumReadSummary tum;
  in.poses = args.poses.empty() ? Trajectory::Fixed(ParsePose(args.pose, "--pose"))
                                : ReadTumTrajectory(args.poses, &tum);
  if (tum.normalised_quaternions > 0)
    notes << "diffloc: note: " << args.poses << ": normalised " << tum.normalised_quaternions
          << " non-unit quaternion(s)\n";
  in.mesh = LoadLocalizerMesh(
      args, in.poses.At(in.poses.IsFixed() ? 0.0 : in.poses.Begin()).position, notes);
  return in;
}

}  // namespace diffloc
