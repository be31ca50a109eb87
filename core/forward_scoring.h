// diffloc: forward scoring — ask a candidate source position what the array would hear from it
// and compare that with what it heard (DESIGN §5.6, beyond the paper).
//
// The path engine (image sources + UTD, core/propagation_paths.h) predicts the arrivals from a
// point x to the array on the localizer's own mesh; a model of the front end merges those it
// could not separate; the prediction is scored against the window's observed arrivals both ways:
// every observed arrival should be explained, and every strong predicted arrival should have been
// heard.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/mesh.h"
#include "core/propagation_paths.h"

namespace diffloc {

struct ForwardOptions {
  // The predicted paths (DESIGN §5.6: up to 2 reflections and 1 diffraction).
  int max_order = 3;
  int max_reflections = 2;
  int max_diffractions = 1;
  // With max_diffractions 2: a predicted path with two diffractions has at most this order (2:
  // the double diffraction round an obstacle's two edges, without its reflections).
  int max_order_two_diffractions = 3;
  // The localizer's mesh is a reconstruction: reflectors are fitted within this (PathOptions).
  double surface_tolerance_m = kNoisySurfaceToleranceM;
  // Predicted arrivals more than this below the strongest are not predicted at all, dB.
  double dynamic_range_db = 30;
  // The front end's time resolution: arrivals closer than its frame and within merge_db of each
  // other reach it as one direction, their energy-weighted mean. An ordinary hop's frame (SRP-
  // PHAT's 512 samples at 16 kHz) and an onset's short frame (64 samples), ms.
  double hop_frame_ms = 32;
  double onset_frame_ms = 4;
  double merge_db = 6;
  // A predicted arrival within strong_db of the strongest and among the heard_count strongest
  // must have been heard; one that no observation matches costs log(ε_miss / (1 + ε_miss)). A
  // front end reports a few directions per hop (ODAS: 4), so weaker ones may go unreported.
  double strong_db = 6;
  int heard_count = 4;
  double epsilon_miss = 0.2;
  // Observed delays count from the first heard arrival. true: the predicted arrival that best
  // matches its direction is the reference; false: the first predicted arrival (DESIGN §5.6 as
  // written), which a weak early path the front end missed shifts.
  bool reference_heard_first = false;

  bool IsValid(std::string* error) const;
};

// One arrival as the array hears it.
struct ObservedArrival {
  Vec3 direction = Vec3::UnitX();  // unit, world frame, towards where the sound came from
  double energy = 1;
  std::optional<double> tau_s;  // after the burst's first arrival (DESIGN §5.5), when measured
};

// One arrival as the forward model predicts it.
struct PredictedArrival {
  Vec3 direction = Vec3::UnitX();
  double delay_s = 0;   // absolute propagation delay
  double level_db = 0;  // energy in the front end's band (500 Hz–4 kHz octaves)
  int group = -1;       // the merge group it belongs to (index into the merged list), or −1
  bool merged = false;  // true for a group's merged direction
};

// The front end's merge (DESIGN §5.6) on `arrivals` sorted strongest first: each arrival not yet
// in a group gathers those after it that are closer in time than frame_s and at most merge_db
// weaker; a group of two or more is appended as one more arrival, its members' energy-weighted
// mean direction (the phantom SRP-PHAT reports for simultaneous arrivals), and its members'
// `group` names it. The members stay: the data decide which one was heard.
void MergeSimultaneousArrivals(std::vector<PredictedArrival>* arrivals, double frame_s,
                               double merge_db);

// The scoring constants shared with the backward likelihood (ParticleFilterOptions).
struct ForwardScoreConstants {
  double sigma_theta_rad = 5.0 * 3.14159265358979323846 / 180.0;  // σ_θ
  double epsilon = 0.2;                                           // ε, explain term floor
  double sigma_tau_s = 0.5e-3;                                    // σ_τ
  double epsilon_tau = 0.2;                                       // ε_τ
};

class ForwardModel {
 public:
  // Builds the path engine on `mesh` (normals into the air). Materials the table does not know
  // are taken as plaster: the localizer's mesh (a scan) seldom names any. Throws InputError for
  // invalid options or a search that would not finish (PathFinder).
  ForwardModel(const Mesh& mesh, const ForwardOptions& options, double speed_of_sound);

  // The arrivals that the array at `array` would hear from a source at x, strongest first within
  // the dynamic range, followed by the merged directions of groups the front end would not
  // separate at time resolution `frame_s`.
  std::vector<PredictedArrival> Predict(const Vec3& x, const PathFinder::ReceiverSide& side,
                                        double frame_s) const;

  const PathFinder& paths() const { return *finder_; }
  const ForwardOptions& options() const { return options_; }

 private:
  ForwardOptions options_;
  std::unique_ptr<PathFinder> finder_;
};

// One window's forward scoring: the array's side of the path search, built once, and the
// observed arrivals.
class ForwardWindow {
 public:
  // The array's side of the search (PathFinder::Prepare), which every source's window at one
  // array pose can share: several tracks score their own arrivals against one side.
  using SharedSide = std::shared_ptr<const PathFinder::ReceiverSide>;
  ForwardWindow(const ForwardModel& model, const Vec3& array, std::vector<ObservedArrival> observed,
                const ForwardScoreConstants& constants);
  // `heard`: every arrival the array heard in the window, against which the strong predicted
  // arrivals are checked (default: `observed`). With several sources, `observed` is one track's
  // own arrivals, which it must explain, while a predicted arrival counts as heard when any
  // source's arrival matches it: the front end reported it, whoever it was assigned to.
  ForwardWindow(const ForwardModel& model, SharedSide side, std::vector<ObservedArrival> observed,
                const ForwardScoreConstants& constants,
                std::optional<std::vector<ObservedArrival>> heard = std::nullopt);
  static SharedSide Prepare(const ForwardModel& model, const Vec3& array);

  // log of the forward likelihood of x (DESIGN §5.6):
  //   Σ_j log(ε + max_k exp(−∠(u_j, u_k)² / 2σ_θ²) · h_jk)
  //   + Σ_{k strong} log((ε_miss + max_j exp(−∠(u_j, u_k)² / 2σ_θ²)) / (1 + ε_miss)),
  // h_jk = (ε_τ + exp(−(τ_j − (τ_k − τ_first))² / 2σ_τ²)) / (1 + ε_τ) when arrival j carries a
  // delay, else 1; a strong arrival in a merge group counts as heard when its own or its group's
  // direction is.
  double LogLikelihood(const Vec3& x) const;
  // The same from a given prediction (for tests and figures).
  double LogLikelihood(const std::vector<PredictedArrival>& predicted) const;
  std::vector<PredictedArrival> Predict(const Vec3& x) const;

  double frame_s() const { return frame_s_; }
  const std::vector<ObservedArrival>& observed() const { return observed_; }
  // The sequences of reflectors and edges prepared on the array's side.
  std::size_t sequences() const { return side_->sequences.size(); }
  // Every valid path from x (before the dynamic range and the merge).
  std::vector<PropagationPath> Paths(const Vec3& x) const {
    return model_->paths().Find(x, *side_);
  }

 private:
  const ForwardModel* model_;
  SharedSide side_;
  std::vector<ObservedArrival> observed_;
  std::optional<std::vector<ObservedArrival>> heard_;  // when not observed_
  ForwardScoreConstants constants_;
  double frame_s_;
  std::optional<ObservedArrival> first_heard_;  // the strongest observed arrival at τ = 0
  template <typename Match>
  double ReferenceDelay(const std::vector<PredictedArrival>& predicted, const Match& match) const;
};

}  // namespace diffloc
