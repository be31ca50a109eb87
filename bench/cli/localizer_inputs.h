// diffloc: what the robot's localizing commands (`localize`, `live`) share on the command line —
// the mesh, the array's poses and the localizer's parameters — and how they are read.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>

#include "core/localizer.h"
#include "core/mesh.h"
#include "core/odas_reader.h"
#include "core/trajectory.h"

namespace diffloc {

struct LocalizerInputArgs {
  std::string mesh, poses, pose, params;
  std::optional<std::string> preset;
  std::optional<int> N_d;
  std::optional<double> hop_s;
  std::optional<std::uint64_t> seed;
  double scale = 1.0;
  std::string up = "z";
};

// --mesh, --poses/--pose, --params, --preset, --nd, --hop, --seed, --scale, --up.
void AddLocalizerInputOptions(CLI::App* sub, LocalizerInputArgs* args);

struct LocalizerInputs {
  LocalizerOptions options;
  OdasReadOptions odas;
  Trajectory poses = Trajectory::Fixed(Pose{});
  Mesh mesh;  // normals oriented from the first pose
};

// Resolves the options (the preset, then the parameter file, then the flags), reads the poses
// and the mesh; notes (normalised quaternions, the mesh's units) go to `notes`. Throws
// InputError naming the option, file, line or key.
LocalizerInputs LoadLocalizerInputs(const LocalizerInputArgs& args, std::ostream& notes);

// The parts of LoadLocalizerInputs, for a caller whose poses arrive later (`live --pose-stream`):
// the options alone, and the mesh with its normals oriented from the array's first position.
void LoadLocalizerSettings(const LocalizerInputArgs& args, LocalizerOptions* options,
                           OdasReadOptions* odas);
Mesh LoadLocalizerMesh(const LocalizerInputArgs& args, const Vec3& first_position,
                       std::ostream& notes);

}  // namespace diffloc
