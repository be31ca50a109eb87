// `diffloc wedges`: the wedges of a mesh (DESIGN §4), printed and optionally written as JSON.
#include <cstdio>
#include <memory>
#include <numbers>

#include "bench/cli/command.h"
#include "bench/cli/mesh_source.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/string_format.h"
#include "core/wedge.h"
#include "core/wedge_json.h"

namespace diffloc {
namespace {

struct WedgesArgs {
  MeshSourceArgs mesh;
  double theta_W_deg = WedgeOptions{}.theta_W_deg;
  std::string out;
};

std::string Format(const char* fmt, double a, double b, double c) {
  std::string buf = StringPrintf(fmt, a, b, c);
  return buf;
}

int RunWedges(const WedgesArgs& args, CommandIo io) {
  WedgeOptions options;
  options.theta_W_deg = args.theta_W_deg;
  std::string why;
  if (!options.IsValid(&why)) throw InputError("--theta-w: " + why);
  std::string source;
  const Mesh mesh = ResolveMesh(args.mesh, nullptr, &source, &io.err);
  const std::vector<Wedge> wedges = ExtractWedges(mesh, options);

  io.out << wedges.size() << " wedges (theta_W = " << options.theta_W_deg << " deg) in " << source
         << "\n";
  if (wedges.empty()) io.err << NoWedgesNote(options.theta_W_deg);
  io.out
      << "   #  a (m)                     b (m)                     length(m)  theta_w(deg)  n\n";
  for (std::size_t i = 0; i < wedges.size(); ++i) {
    const Wedge& w = wedges[i];
    std::string line = StringPrintf("%4zu  ", i);
    io.out << line << Format("(%6.3f, %6.3f, %6.3f)  ", w.a.x(), w.a.y(), w.a.z())
           << Format("(%6.3f, %6.3f, %6.3f)  ", w.b.x(), w.b.y(), w.b.z())
           << Format("%9.3f  %12.1f  %5.3f\n", w.Length(), w.theta_w * 180 / std::numbers::pi, w.n);
  }
  if (!args.out.empty()) {
    WriteFileAtomically(args.out, WedgesToJson(wedges, options).dump(2) + "\n");
    io.out << "wrote " << args.out << "\n";
  }
  return 0;
}

}  // namespace

void AddWedgesCommand(CLI::App* sub, CommandIo io, CommandAction* action) {
  const auto args = BindCommand<WedgesArgs>(sub, io, action, RunWedges);
  AddMeshSourceOptions(sub, &args->mesh, /*positional=*/false);
  sub->add_option("--theta-w", args->theta_W_deg,
                  "theta_W: minimum angle between the two face normals, degrees")
      ->capture_default_str();
  sub->add_option("--out", args->out, "Write wedges.json here");
}

}  // namespace diffloc
