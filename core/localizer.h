// diffloc: the localizer — per window, backward ray tracing then the particle filter
// (DESIGN §5). It sees only what a real robot has: a mesh, poses and ODAS output.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/backward_tracer.h"
#include "core/odas_reader.h"
#include "core/particle_filter.h"
#include "core/source_tracks.h"
#include "core/trajectory.h"

namespace diffloc {

struct LocalizerOptions {
  double window_s = 0.2;  // the paper's 200 ms budget per estimate
  std::uint64_t seed = 1;
  TracerOptions tracer;
  ParticleFilterOptions filter;
  ForwardOptions forward;  // used by the forward and hybrid likelihoods (DESIGN §5.6)
  TrackOptions tracks;     // several sources at once when tracks.max_sources > 1 (issue 28)
  // A window without observations (a talker between syllable onsets, a pause) reports the last
  // window's estimates (one per track that reported in it) when that window is at most hold_s
  // before (0: off). Such a row carries the held position and cloud with zero ray counts and
  // has_observations false; the particles do not move. 2 s (the diffloc preset): the time a
  // talker walking at about 1 m/s needs to move the cut-off error's c = 2 m, past which a held
  // estimate of a walker would count as none anyway; the paper's filter holds nothing
  // (docs/decisions/2026-12-24-hold-through-silence.md).
  double hold_s = 2.0;

  bool IsValid(std::string* error) const;
};

// One row of estimates.csv (DESIGN §8).
struct WindowEstimate {
  double t = 0;  // window centre
  bool has_observations = false;
  bool converged = false;        // an estimate was reported
  Vec3 position = Vec3::Zero();  // meaningful when converged
  double gv = 0;                 // det Σ of the particle cloud
  double axis_m = 0;             // √λ_max(Σ), m
  double ess = 0;                // effective sample size of the weights (before resampling)
  TraceCounts counts;
  double trace_ms = 0, filter_ms = 0;  // measured, for the report only
  // Which source track the estimate belongs to (always 0 with max_sources 1): stable while the
  // track lives. Several rows of one window share t, one per track that got trees.
  int source_id = 0;
};

class Localizer {
 public:
  // Precomputes the wedges of `mesh` (normals into the air). Throws InputError.
  Localizer(const Mesh& mesh, const LocalizerOptions& options);

  // One window: directions already in the world frame, the array at `array`. With
  // tracks.max_sources > 1 the first row of StepSources.
  WindowEstimate Step(double t, const Vec3& array, const std::vector<WorldDirection>& directions);
  // The same for several sources: one row per track that got trees this window (by id), or one
  // row without an estimate when none did; {Step(…)} with max_sources 1.
  std::vector<WindowEstimate> StepSources(double t, const Vec3& array,
                                          const std::vector<WorldDirection>& directions);

  // Every window from 0 to the last hop. Each hop's directions are rotated into the world with
  // the pose at its time; the array position is the pose at the window's centre. Throws
  // InputError when the poses do not cover the observations.
  // `after_each`, when given, is called after every window with its estimate (the localizer's
  // state, e.g. last_forward(), is that window's).
  std::vector<WindowEstimate> Run(
      const std::vector<OdasHop>& hops, const Trajectory& poses,
      const std::function<void(const WindowEstimate&)>& after_each = {});

  const LocalizerOptions& options() const { return options_; }
  const BackwardTracer& tracer() const { return tracer_; }
  const ParticleFilter& filter() const { return filter_; }
  // The particles of the one filter, or of every track with max_sources > 1.
  std::vector<Vec3> particles() const {
    return tracks_ ? tracks_->particles() : filter_.particles();
  }
  // The forward model (nullptr unless the likelihood is forward or hybrid).
  const ForwardModel* forward() const { return forward_.get(); }
  // The trees of the last window with observations (for figures and inspection).
  const std::vector<RayPathTree>& last_trees() const { return last_trees_; }
  // The forward scoring of the last window with observations (nullptr without the forward model
  // or before the first such window): what the particles were scored by.
  const ForwardWindow* last_forward() const { return last_forward_ ? &*last_forward_ : nullptr; }

 private:
  LocalizerOptions options_;
  BackwardTracer tracer_;
  ParticleFilter filter_;
  std::unique_ptr<SourceTracks> tracks_;   // built when max_sources > 1
  std::unique_ptr<ForwardModel> forward_;  // built when the likelihood uses it
  std::vector<RayPathTree> last_trees_;
  std::optional<ForwardWindow> last_forward_;
  // A window without observations at t: one row without an estimate, or the held rows.
  std::vector<WindowEstimate> Held(double t) const;

  std::vector<WindowEstimate> last_reports_;  // the last window's reported rows, for hold_s
};

// The localizer fed one hop at a time, as a robot's stream brings them (`diffloc live`): each
// window is stepped as soon as a hop at or past its end arrives, and the last one at Finish, with
// the directions, poses and window centres Localizer::Run uses (Run is this stream over a file's
// hops), so that a stream gives Run's estimates row for row.
class LocalizerStream {
 public:
  using Sink = std::function<void(const WindowEstimate&)>;
  // `localizer` and `poses` must outlive the stream; `sink` gets every window's estimate in order.
  LocalizerStream(Localizer* localizer, const Trajectory* poses, Sink sink);
  // One hop (array-frame directions). Throws InputError, adding nothing, when it comes before the
  // previous hop or the poses do not cover its time (within 50 ms).
  void Add(const OdasHop& hop);
  // Steps the windows up to the last hop's (nothing when no hop came).
  void Finish();
  // Windows stepped so far.
  long long windows() const { return k_; }

 private:
  void Close();  // steps window k_ with the directions gathered for it

  Localizer* localizer_;
  const Trajectory* poses_;
  Sink sink_;
  long long k_ = 0;  // the open window
  std::vector<WorldDirection> directions_;
  int burst_ = 0;  // bursts (objects with delayed directions) in the open window
  int hop_ = 0;    // hops added to the open window
  double last_t_ = -1e300;
  bool added_ = false;
};

// estimates.csv (DESIGN §8): t,x,y,z,converged,gv,axis_m,ess,n_direct,n_reflection,
// n_diffraction,trace_ms,filter_ms,rays_cut,source; x, y, z empty for windows without an
// estimate; rays_cut counts the rays the window's max_rays cap refused; source is the track's
// id (rows of one window share t, by source).
inline constexpr const char* kEstimatesCsvHeader =
    "t,x,y,z,converged,gv,axis_m,ess,n_direct,n_reflection,n_diffraction,trace_ms,filter_ms,"
    "rays_cut,source";
std::string EstimatesToCsv(const std::vector<WindowEstimate>& estimates);
// Reads estimates.csv in this layout or the two before it (without source; before axis_m, ess
// and rays_cut); only t, x, y, z, converged and source are read back. Throws InputError
// "FILE:LINE: …" for another header, a malformed row, a negative source or rows out of order
// (time, then source).
std::vector<WindowEstimate> ReadEstimatesCsv(const std::filesystem::path& path);

}  // namespace diffloc
