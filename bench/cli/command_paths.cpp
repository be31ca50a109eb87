// `diffloc paths`: every propagation path between one source and one receiver (DESIGN §6.1, §8).
#include <cstdio>
#include <memory>
#include <optional>

#include "bench/cli/command.h"
#include "bench/cli/mesh_source.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/materials.h"
#include "core/string_format.h"
#include "scenarios/simulation.h"
#include "sim/paths_json.h"

namespace diffloc {
namespace {

std::string KnownMaterials() {
  std::string names;
  for (const Material& m : MaterialTable()) names += (names.empty() ? "" : ", ") + m.name;
  return names;
}

struct PathsArgs {
  std::string scenario;
  double time_s = 0;
  int source_id = 0;  // with --scenario: which of its sources
  MeshSourceArgs mesh;
  std::string source, receiver;
  std::optional<int> max_order, max_diffractions;
  std::optional<double> surface_tolerance_m;
  std::string material = "plaster";
  std::string out;
};

int RunPaths(const PathsArgs& args, CommandIo io) {
  Mesh mesh;
  PathOptions options;
  Vec3 source, receiver;
  if (!args.scenario.empty()) {
    if (!args.mesh.mesh_path.empty() || !args.mesh.room.empty() || !args.source.empty() ||
        !args.receiver.empty())
      throw InputError("give either --scenario or --mesh/--room with --source and --receiver");
    const Scenario scenario = LoadScenario(args.scenario);
    if (!(args.time_s >= 0 && args.time_s <= scenario.duration_s))
      throw InputError("--time: must be within the scenario's 0 .. " +
                       std::to_string(scenario.duration_s) + " s");
    mesh = TrueMesh(scenario);
    ValidateScenarioGeometry(scenario, mesh);
    options = scenario.MakePathOptions();
    if (!(args.source_id >= 0 && args.source_id < static_cast<int>(scenario.sources.size())))
      throw InputError("--source-id: the scenario has " + std::to_string(scenario.sources.size()) +
                       " source(s), numbered from 0");
    source = scenario.sources[args.source_id].track.At(args.time_s);
    receiver = RobotPoseAt(scenario, args.time_s).pose.position;
  } else {
    if (args.source.empty() || args.receiver.empty())
      throw InputError("--source x,y,z and --receiver x,y,z are required without --scenario");
    mesh = ResolveMesh(args.mesh, nullptr, nullptr, &io.err);
    if (!FindMaterial(args.material))
      throw InputError("--material: '" + args.material + "' is not a material (" +
                       KnownMaterials() + ")");
    const std::vector<std::string> replaced =
        ReplaceUnknownMaterials(&mesh.material_names, args.material);
    if (!replaced.empty()) {
      std::string names;
      for (const std::string& n : replaced) names += (names.empty() ? "'" : ", '") + n + "'";
      io.err << "diffloc: note: materials " << names << " are not in the table; they are "
             << args.material << " (--material; known: " << KnownMaterials() << ")\n";
    }
    source = ParseVec3(args.source, "--source");
    receiver = ParseVec3(args.receiver, "--receiver");
  }
  // A reconstruction or a file (a scan, a SLAM mesh) is noisy: fit its reflectors.
  if (args.mesh.reconstructed || !args.mesh.mesh_path.empty())
    options.surface_tolerance_m = kNoisySurfaceToleranceM;
  if (args.surface_tolerance_m) options.surface_tolerance_m = *args.surface_tolerance_m;
  if (args.max_order) options.max_order = *args.max_order;
  if (args.max_diffractions) options.max_diffractions = *args.max_diffractions;
  std::string why;
  if (!options.IsValid(&why))
    throw InputError("--max-order/--max-diffractions/--surface-tolerance: " + why);
  const PathFinder finder(mesh, options);
  const std::vector<PropagationPath> paths = finder.Find(source, receiver);
  io.out << paths.size() << " paths (max order " << options.max_order << ", up to "
         << options.max_diffractions << " diffractions; " << finder.polygons().size()
         << " reflectors, " << finder.wedges().size() << " wedges";
  if (options.surface_tolerance_m > 0)
    io.out << ", fitted within " << options.surface_tolerance_m << " m";
  io.out << ")\n";
  if (finder.unconverged_paths() > 0)
    io.err << "diffloc: note: " << finder.unconverged_paths()
           << " two-edge path(s) dropped: the equal-angle iteration did not converge\n";
  io.out << "  delay(ms)  length(m)  order  kind                                   250Hz(dB) "
            "2kHz(dB)\n";
  for (const PropagationPath& p : paths) {
    std::string line;
    const BandArray db = p.GainDb();
    line = StringPrintf("  %9.3f  %9.3f  %5d  %-38s %9.1f %8.1f\n", p.delay_s * 1e3, p.length_m,
                        p.order, p.kind.c_str(), db[2], db[5]);
    io.out << line;
  }
  if (!args.out.empty()) {
    WriteFileAtomically(args.out, PathsToJson(paths, source, receiver).dump(2) + "\n");
    io.out << "wrote " << args.out << "\n";
  }
  return 0;
}

}  // namespace

void AddPathsCommand(CLI::App* sub, CommandIo io, CommandAction* action) {
  const auto args = BindCommand<PathsArgs>(sub, io, action, RunPaths);
  sub->add_option("--scenario", args->scenario, "Built-in scenario name or YAML file");
  sub->add_option("--time", args->time_s, "Time in the scenario, s")->capture_default_str();
  sub->add_option("--source-id", args->source_id, "With --scenario: which of its sources (from 0)")
      ->capture_default_str();
  AddMeshSourceOptions(sub, &args->mesh, /*positional=*/false);
  sub->add_option("--source", args->source, "Source position x,y,z (with --mesh or --room)");
  sub->add_option("--receiver", args->receiver, "Receiver position x,y,z (with --mesh or --room)");
  sub->add_option("--max-order", args->max_order, "Reflections + diffractions per path");
  sub->add_option("--max-diffractions", args->max_diffractions, "Diffractions per path (0..2)");
  sub->add_option("--surface-tolerance", args->surface_tolerance_m,
                  "Fit reflectors as planar regions within this many metres (default 0.03 for "
                  "--reconstructed and --mesh, 0 = exact planes otherwise)");
  sub->add_option("--material", args->material,
                  "With --mesh: the material of surfaces whose material is not in the table")
      ->capture_default_str();
  sub->add_option("--out", args->out, "Write paths.json here");
}

}  // namespace diffloc
