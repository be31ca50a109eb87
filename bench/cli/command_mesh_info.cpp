// `diffloc mesh-info`: what a mesh holds — triangles, bounds, open edges, components, wedges.
#include <cstdio>
#include <memory>

#include "bench/cli/command.h"
#include "bench/cli/mesh_source.h"
#include "core/string_format.h"
#include "core/wedge.h"

namespace diffloc {
namespace {

int RunMeshInfo(const MeshSourceArgs& args, CommandIo io) {
  MeshLoadSummary summary;
  std::string source;
  const Mesh mesh = ResolveMesh(args, &summary, &source, &io.err);
  const Box3 box = mesh.Bounds();
  const Vec3 size = box.sizes();
  std::string buf;
  io.out << "mesh:               " << source << "\n";
  io.out << "triangles:          " << mesh.NumTriangles() << " (" << summary.triangles_in_file
         << " read, " << summary.clean.degenerate_triangles_dropped << " degenerate dropped)\n";
  io.out << "vertices:           " << mesh.vertices.size() << "\n";
  buf = StringPrintf("bounds:             (%.3f, %.3f, %.3f) .. (%.3f, %.3f, %.3f) m\n",
                     box.min().x(), box.min().y(), box.min().z(), box.max().x(), box.max().y(),
                     box.max().z());
  io.out << buf;
  buf = StringPrintf("size:               %.3f x %.3f x %.3f m\n", size.x(), size.y(), size.z());
  io.out << buf;
  io.out << "boundary edges:     " << summary.boundary_edges << "\n";
  io.out << "non-manifold edges: " << summary.non_manifold_edges << "\n";
  io.out << "components:         " << summary.components << "\n";
  io.out << "closed:             " << (summary.closed ? "yes" : "no") << "\n";
  io.out << "materials:          ";
  for (std::size_t i = 0; i < mesh.material_names.size(); ++i)
    io.out << (i ? ", " : "") << mesh.material_names[i];
  io.out << "\n";
  const std::size_t wedges = ExtractWedges(mesh).size();
  io.out << "wedges:             " << wedges << " (theta_W = " << WedgeOptions{}.theta_W_deg
         << " deg)\n";
  if (wedges == 0) io.err << NoWedgesNote(WedgeOptions{}.theta_W_deg);
  return 0;
}

}  // namespace

void AddMeshInfoCommand(CLI::App* sub, CommandIo io, CommandAction* action) {
  const auto args = BindCommand<MeshSourceArgs>(sub, io, action, RunMeshInfo);
  AddMeshSourceOptions(sub, args.get(), /*positional=*/true);
}

}  // namespace diffloc
