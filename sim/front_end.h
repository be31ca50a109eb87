// diffloc: the front ends behind one interface — what turns the sound at the array into the
// directions (and, for bursts, delays) the localizer reads (DESIGN §6). Each kind is one class
// behind FrontEnd, found by its scenario name in FrontEndTypes(): a new front end is its own
// files plus one row of that table.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "core/propagation_paths.h"
#include "sim/array_signal.h"
#include "sim/front_end_common.h"
#include "sim/geometric_front_end.h"
#include "sim/mic_array.h"
#include "sim/odas_writer.h"
#include "sim/onset_front_end.h"
#include "sim/source_signal.h"
#include "sim/srp_phat.h"

namespace diffloc {

// What a front end hears: the propagation paths of the scene (a model of an array's localizer)
// or the array's recording (a localizer run on the audio).
enum class FrontEndInput { kPaths, kAudio };

// What a front end reports over a run.
struct Observations {
  std::vector<OdasFrame> hops;  // one per hop, time_stamp = h, directions in the array's frame
  // Kinds that time bursts (onset): every onset with its arrivals, and one ODAS object per onset
  // with arrivals, at the hop holding it; empty for the others.
  std::vector<Onset> onsets;
  std::vector<OdasFrame> onset_frames;

  // The hops and the onsets' objects as one stream, in time order (InterleaveOnsetFrames).
  std::vector<OdasFrame> Frames() const;
};

// Everything a front end may be built from; each kind reads its own part.
struct FrontEndContext {
  FrontEndCommon common;  // hop, directions per hop, background noise
  double speed_of_sound = kDefaultSpeedOfSound;
  // Path-level kinds: the error model and each source's band profile and level (at least one).
  GeometricFrontEndOptions geometric;
  std::vector<SignalClass> sources;
  // Audio kinds: the array and its sample rate, the SRP-PHAT settings (hop and max_directions
  // already in samples and count from `common`), the onset kind's own.
  MicArray array = MicArray::Cube(0.3);
  double sample_rate_hz = 16000.0;
  SrpPhatOptions srp;
  OnsetOptions onset;
};

class FrontEnd {
 public:
  virtual ~FrontEnd() = default;
  virtual FrontEndInput input() const = 0;

  // kPaths only. One hop's directions (array frame, strongest first) from `sources`, each
  // source's paths of this hop in world coordinates and whether it sounds (source k is the
  // context's sources[k]); `world_to_array` rotates world vectors into the array's frame; `rng`
  // is the front end's random stream.
  virtual std::vector<ObservedDirection> HearPaths(const std::vector<SourcePaths>& sources,
                                                   const Eigen::Quaterniond& world_to_array,
                                                   std::mt19937_64& rng) const;
  // kAudio only. Hops 0 … hop_count − 1 of `audio` (one channel per microphone of the context's
  // array, at its sample rate; hop h's frame ends at sample (h + 1)·hop, samples past the end
  // are zero). Throws InputError for a channel count other than the array's.
  virtual Observations HearAudio(const Channels& audio, long long hop_count) const;
};

// One row of the table: the name a scenario's frontend.kind (and `doa --frontend`) gives, what
// it hears, one line for --help and `diffloc keys`, how to build it (throws InputError for
// invalid settings), and the suffix a built-in scenario's name takes when the grid hears its
// scene through this front end (scenarios/scenario_grid.h; empty for none).
struct FrontEndType {
  const char* name;
  FrontEndInput input;
  const char* summary;
  std::unique_ptr<FrontEnd> (*make)(const FrontEndContext& context);
  const char* suffix;
};

// Every front end, in the order help texts list them.
const std::vector<FrontEndType>& FrontEndTypes();
// The row named `name`, or null.
const FrontEndType* FindFrontEndType(const std::string& name);
// The names, comma-separated, for error messages and help.
std::string FrontEndNames(FrontEndInput input);
std::string FrontEndNames();
// Builds the front end `name`. Throws InputError naming the choices for an unknown name.
std::unique_ptr<FrontEnd> MakeFrontEnd(const std::string& name, const FrontEndContext& context);

}  // namespace diffloc
