// `diffloc render KIND (--scenario S [--seed N] | --results DIR | --mesh M [--poses P | --pose X]
// [--estimates E] [--truth T]) [--out FILE.png] [--size WxH]`: one figure of DESIGN §13, drawn
// offscreen (OSMesa), written as PNG — of a built-in run, a results folder, or your own data.
#include <cstdio>
#include <memory>
#include <optional>

#include "bench/cli/command.h"
#include "bench/cli/mesh_source.h"
#include "bench/eval/figures.h"
#include "core/error.h"

namespace diffloc {
namespace {

struct RenderArgs {
  std::string kind, scenario, results, out, size = "1600x1000";
  std::uint64_t seed = 0;
  MeshSourceArgs mesh;  // --mesh, --scale, --up, --interior (no --room: scenarios draw those)
  std::string poses, pose, estimates, truth;
};

// The user's own data the options name, or nullopt when none was given. The mesh's normals are
// oriented from the array's first position unless --interior says otherwise, as `localize` does.
std::optional<OwnData> ReadOwnData(const RenderArgs& args, CommandIo io) {
  if (args.mesh.mesh_path.empty() && args.poses.empty() && args.pose.empty() &&
      args.estimates.empty() && args.truth.empty())
    return std::nullopt;
  if (!args.poses.empty() && !args.pose.empty())
    throw InputError("give at most one of --poses FILE and --pose x,y,z[,qx,qy,qz,qw]");
  OwnData own;
  if (!args.pose.empty()) own.poses = Trajectory::Fixed(ParsePose(args.pose, "--pose"));
  if (!args.poses.empty()) own.poses = ReadTumTrajectory(args.poses);
  if (!args.estimates.empty()) own.estimates = ReadEstimatesCsv(args.estimates);
  if (!args.truth.empty()) own.truth = ReadTruthCsv(args.truth);
  if (!args.mesh.mesh_path.empty()) {
    MeshSourceArgs mesh = args.mesh;
    if (!mesh.interior && own.poses) {
      const Vec3 p = own.poses->At(own.poses->IsFixed() ? 0.0 : own.poses->Begin()).position;
      mesh.interior =
          std::to_string(p.x()) + "," + std::to_string(p.y()) + "," + std::to_string(p.z());
    }
    own.mesh = ResolveMesh(mesh, nullptr, nullptr, &io.err);
    own.name = std::filesystem::path(args.mesh.mesh_path).filename().string();
  } else {
    own.name = std::filesystem::path(args.estimates.empty() ? args.truth : args.estimates)
                   .filename()
                   .string();
  }
  return own;
}

int RunRender(const RenderArgs& args, CommandIo io) {
  FigureRequest r;
  r.kind = args.kind;
  r.scenario = args.scenario;
  r.results = args.results;
  r.seed = args.seed;
  char x = 0, extra = 0;
  if (std::sscanf(args.size.c_str(), "%d%c%d%c", &r.width, &x, &r.height, &extra) != 3 || x != 'x')
    throw InputError("--size " + args.size + ": expected WIDTHxHEIGHT, e.g. 1600x1000");
  if (r.width < 200 || r.height < 150 || r.width > 8192 || r.height > 8192)
    throw InputError("--size " + args.size + ": each side must be in [200, 8192] x [150, 8192]");
  r.own = ReadOwnData(args, io);
  const std::string out = args.out.empty() ? args.kind + ".png" : args.out;
  const render::Image image = RenderFigure(r);
  render::WritePng(image, out);
  io.err << "wrote " << out << " (" << image.width() << "x" << image.height() << ")\n";
  return 0;
}

}  // namespace

void AddRenderCommand(CLI::App* sub, CommandIo io, CommandAction* action) {
  auto args = std::make_shared<RenderArgs>();
  std::string kinds;
  for (const std::string& k : FigureKinds()) kinds += (kinds.empty() ? "" : " | ") + k;
  sub->add_option("kind", args->kind, kinds)->required();
  sub->add_option("--scenario", args->scenario,
                  "Built-in name or YAML (scene-*, error-time, onsets)");
  sub->add_option("--seed", args->seed, "Seed (default: the scenario's)");
  sub->add_option("--results", args->results, "A `diffloc bench` folder (nd-sweep, suite)");
  sub->add_option("--mesh", args->mesh.mesh_path, "Your mesh of the room (scene-*)");
  sub->add_option("--scale", args->mesh.scale, "Scale of the mesh file's coordinates")
      ->capture_default_str();
  sub->add_option("--up", args->mesh.up, "The mesh file's up axis")
      ->check(CLI::IsMember({"z", "y"}))
      ->capture_default_str();
  sub->add_option("--interior", args->mesh.interior,
                  "A point in the air, x,y,z (default: the array's first position)");
  sub->add_option("--poses", args->poses, "The array's TUM trajectory");
  sub->add_option("--pose", args->pose, "A fixed array pose x,y,z[,qx,qy,qz,qw]");
  sub->add_option("--estimates", args->estimates, "estimates.csv from `localize` or `run`");
  sub->add_option("--truth", args->truth, "truth.csv, if you know where the source was");
  sub->add_option("--out", args->out, "PNG file (default KIND.png)");
  sub->add_option("--size", args->size, "WIDTHxHEIGHT")->capture_default_str();
  sub->callback([=] { *action = [=] { return RunRender(*args, io); }; });
}

}  // namespace diffloc
