// Accuracy gates: fixed-seed scenarios end to end (simulate → ODAS text → localize → score), the
// median over 5 seeds of each seed's cut-off error (DESIGN §8, c = 2 m: a window without an
// estimate counts c, so silence cannot pass a gate) and of its mean L2 error over the windows
// with an estimate, each held below a bound. Each bound is the median of the 10-seed suite
// (results/paper_suite_seeds.csv when the gate was set) plus three of its interquartile ranges,
// and at least 0.15 m above it, rounded up to 0.05 m: a regression in the simulator, the tracer
// or the filter moves the median by more than that, one unlucky draw does not. A bound at or
// above c would assert nothing; where the suite's median is c the gate asserts that instead (at
// least 1.9 m), so that a change that fixes it shows. These are the slow tests (ctest label
// "slow").
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "bench/eval/experiment.h"
#include "core/statistics.h"

namespace diffloc {
namespace {

struct Medians {
  double ra_cutoff = NAN, da_cutoff = NAN;   // median over seeds of the cut-off error (c = 2 m)
  double ra = NAN, da = NAN;                 // median over seeds of the mean L2 error
  double ra_fraction = 0, da_fraction = 0;   // median share of active windows with an estimate
  double da_direct = 0, da_diffraction = 0;  // median rays per window with sound
  std::vector<ExperimentResult> runs;
};

// Seeds scenario.seed … scenario.seed + seeds − 1, RA-SSL (N_d = 0) and DA-SSL (N_d = da_N_d).
Medians RunGate(const std::string& name, Preset preset, int seeds = 5, double duration_s = 0,
                int da_N_d = 5) {
  Scenario s = LoadScenario(name);
  if (duration_s > 0) s.duration_s = duration_s;
  const PreparedScenario p = PrepareScenario(s);
  const LocalizerOptions base = PresetOptions(preset);
  const std::vector<Method> methods{MakeMethod(PresetName(preset), base, 0),
                                    MakeMethod(PresetName(preset), base, da_N_d)};
  Medians m;
  std::vector<double> ra_cut, da_cut, ra, da, raf, daf, direct, diffraction;
  for (int k = 0; k < seeds; ++k) {
    m.runs.push_back(RunSeed(p, s.seed + k, methods));
    const ExperimentResult& r = m.runs.back();
    ra_cut.push_back(r.runs[0].score.cutoff_error_m);
    da_cut.push_back(r.runs[1].score.cutoff_error_m);
    ra.push_back(r.runs[0].score.mean_l2_m);
    da.push_back(r.runs[1].score.mean_l2_m);
    raf.push_back(r.runs[0].score.fraction_estimated);
    daf.push_back(r.runs[1].score.fraction_estimated);
    direct.push_back(r.runs[1].mean_direct);
    diffraction.push_back(r.runs[1].mean_diffraction);
  }
  m.ra_cutoff = SpreadOf(ra_cut).median;
  m.da_cutoff = SpreadOf(da_cut).median;
  m.ra = SpreadOf(ra).median;
  m.da = SpreadOf(da).median;
  m.ra_fraction = SpreadOf(raf).median;
  m.da_fraction = SpreadOf(daf).median;
  m.da_direct = SpreadOf(direct).median;
  m.da_diffraction = SpreadOf(diffraction).median;
  std::printf(
      "%s (%s, %.0f s, %d seeds): median cut-off RA %.3f m, DA %.3f m; mean RA %.3f m, "
      "DA %.3f m; windows with an estimate RA %.0f %%, DA %.0f %%\n",
      name.c_str(), PresetName(preset).c_str(), s.duration_s, seeds, m.ra_cutoff, m.da_cutoff, m.ra,
      m.da, 100 * m.ra_fraction, 100 * m.da_fraction);
  return m;
}

// Both presets' RA-SSL and DA-SSL on the same simulations (the signal-level scenarios, whose
// audio is the slow part): index 0 = paper, 1 = diffloc.
std::array<Medians, 2> RunBothPresets(const std::string& name, int seeds, double duration_s = 0) {
  Scenario s = LoadScenario(name);
  if (duration_s > 0) s.duration_s = duration_s;
  const PreparedScenario p = PrepareScenario(s);
  std::vector<Method> methods;
  for (const Preset preset : {Preset::kPaper, Preset::kDiffloc})
    for (int N_d : {0, 5})
      methods.push_back(MakeMethod(PresetName(preset), PresetOptions(preset), N_d));
  std::array<Medians, 2> out;
  std::array<std::vector<double>, 2> ra_cut, da_cut, ra, da, raf, daf;
  for (int k = 0; k < seeds; ++k) {
    const ExperimentResult r = RunSeed(p, s.seed + k, methods);
    for (int q = 0; q < 2; ++q) {
      ra_cut[q].push_back(r.runs[2 * q].score.cutoff_error_m);
      da_cut[q].push_back(r.runs[2 * q + 1].score.cutoff_error_m);
      ra[q].push_back(r.runs[2 * q].score.mean_l2_m);
      da[q].push_back(r.runs[2 * q + 1].score.mean_l2_m);
      raf[q].push_back(r.runs[2 * q].score.fraction_estimated);
      daf[q].push_back(r.runs[2 * q + 1].score.fraction_estimated);
    }
  }
  for (int q = 0; q < 2; ++q) {
    out[q].ra_cutoff = SpreadOf(ra_cut[q]).median;
    out[q].da_cutoff = SpreadOf(da_cut[q]).median;
    out[q].ra = SpreadOf(ra[q]).median;
    out[q].da = SpreadOf(da[q]).median;
    out[q].ra_fraction = SpreadOf(raf[q]).median;
    out[q].da_fraction = SpreadOf(daf[q]).median;
  }
  return out;
}

struct Gate {
  const char* scenario;
  double max_ra, max_da;                            // bounds on the medians of the mean error (m)
  double max_ra_cutoff = 2.0, max_da_cutoff = 2.0;  // bounds on the medians of the cut-off error
};

// The default preset (diffloc) on the geometric front end. The mean-error bounds were set from
// the suite with sigma_axis 0.5 m and still hold (it is 2 m now: a larger one reports more windows
// and never changes a reported one); the cut-off bounds from the suite with 1.0 m,
// whose 10-seed medians [IQR] of the cut-off error (m), RA-SSL / DA-SSL, were: static-clap-nlos
// 0.26 [0.24, 0.28] / 0.25 [0.23, 0.27], moving-clap 0.74 [0.65, 0.75] / 0.72 [0.72, 0.75],
// cluttered-clap 0.53 [0.51, 0.57] / 0.39 [0.38, 0.44], static-clap-los 0.23 [0.21, 0.25] / 0.37
// [0.31, 0.45], static-clap-nlos-tiled 0.34 [0.30, 0.40] / 0.30 [0.27, 0.34], partition-clap 0.81
// [0.77, 0.85] / 0.36 [0.35, 0.40].
TEST(AccuracyGate, GeometricFrontEndMedians) {
  for (const Gate& g :
       {Gate{"static-clap-nlos", 0.40, 0.40, 0.45, 0.45},
        Gate{"moving-clap", 1.05, 1.10, 1.05, 0.90}, Gate{"cluttered-clap", 0.75, 0.70, 0.75, 0.60},
        Gate{"static-clap-los", 0.50, 0.75, 0.40, 0.85},
        Gate{"static-clap-nlos-tiled", 0.55, 0.60, 0.65, 0.55},
        Gate{"partition-clap", 1.00, 0.55, 1.05, 0.55}}) {
    SCOPED_TRACE(g.scenario);
    const Medians m = RunGate(g.scenario, Preset::kDiffloc);
    EXPECT_LT(m.ra_cutoff, g.max_ra_cutoff);
    EXPECT_LT(m.da_cutoff, g.max_da_cutoff);
    EXPECT_LT(m.ra, g.max_ra);
    EXPECT_LT(m.da, g.max_da);
    EXPECT_GT(m.ra_fraction, 0.6);
    EXPECT_GT(m.da_fraction, 0.6);
    EXPECT_GT(m.da_diffraction, 5.0);
    for (const ExperimentResult& r : m.runs) EXPECT_EQ(r.runs[0].mean_diffraction, 0.0);
  }
}

// The improvement DA-SSL must show where the sound reaches the array around a thin partition's
// edges (measured over 10 seeds: 0.77 → 0.41 m, 86 %): at least 30 %.
bool DiffractionHelps(const Medians& m) { return m.ra / m.da - 1.0 >= 0.30; }

TEST(AccuracyGate, PartitionDiffractionBeatsReflectionByThirtyPercent) {
  const Medians m = RunGate("partition-clap", Preset::kDiffloc);
  EXPECT_TRUE(DiffractionHelps(m)) << m.ra << " vs " << m.da;
  // The gate catches the regression it is for: with N_d = 0 in place of DA-SSL's 5 (no
  // diffraction rays) the same runs show no improvement and fail it.
  const Medians broken = RunGate("partition-clap", Preset::kDiffloc, 5, 0, /*da_N_d=*/0);
  EXPECT_FALSE(DiffractionHelps(broken)) << broken.ra << " vs " << broken.da;
}

// Male speech behind the box: DA-SSL beats RA-SSL under the default preset (measured medians
// 0.73 [0.05] against 3.65 [1.57] m: speech's directions are noisier than σ_θ = 5° assumes, and
// RA-SSL's product of trees lands in a wrong mode on most seeds). Only DA-SSL's bound is tight.
// By the cut-off error (10-seed medians 2.00 [1.38, 2.00] against 0.60 [0.56, 0.61]) RA-SSL's
// wrong mode costs c in most windows.
TEST(AccuracyGate, SpeechBehindTheBoxNeedsDiffraction) {
  const Medians m = RunGate("static-speech-nlos", Preset::kDiffloc);
  EXPECT_LT(m.da, 0.90);
  EXPECT_LT(m.da, m.ra);
  EXPECT_LT(m.da_cutoff, 0.80);
  EXPECT_LT(m.da_cutoff, m.ra_cutoff);
}

// Where every arrival passes one edge (the L corridor's inner corner at x = 6, y = 2), both
// methods converge on the edge itself, not on the source 4.1 m beyond it: every backward tree
// passes the edge, and the product of the trees is largest where all of them meet. Asserted as
// it is, so that a change that fixes it (delays between arrivals, DESIGN §5.5) shows.
TEST(AccuracyGate, LCorridorConvergesOnTheCorner) {
  const Medians m = RunGate("l-corridor-clap", Preset::kDiffloc, 3);
  for (const ExperimentResult& r : m.runs)
    for (const MethodRun& run : r.runs) {
      std::vector<double> to_edge;
      for (const WindowEstimate& e : run.estimates)
        if (e.converged) to_edge.push_back(std::hypot(e.position.x() - 6.0, e.position.y() - 2.0));
      ASSERT_FALSE(to_edge.empty());
      EXPECT_LT(SpreadOf(to_edge).median, 0.6) << run.method << " seed " << r.seed;
    }
  EXPECT_GT(m.ra, 3.5);
  EXPECT_GT(m.da, 3.5);
}

// The signal-level front end (audio + SRP-PHAT), first 15 s: SRP-PHAT's peaks above the reader's
// E = 0.3 are about one arrival per window. One bearing has little range: the default preset
// reports the long cloud with its uncertainty (σ_axis = c) — RA-SSL's mean sits near the source,
// DA-SSL's diffracted rays pull it off (10-seed medians of the cut-off error over 30 s: RA-SSL
// 0.52 [0.48, 0.53] m, DA-SSL 1.64 [1.58, 1.78] m; it was c for both with σ_axis 1 m); the
// paper's det test reports the bearing as a position (RA-SSL: mean error 0.58 [0.18] m, cut-off
// error 0.63 [0.58, 0.70] m).
TEST(AccuracyGate, SignalLevelFrontEnd) {
  const Medians ours = RunGate("static-clap-nlos-srp", Preset::kDiffloc, 3, 15);
  EXPECT_LT(ours.ra_cutoff, 1.0);
  EXPECT_LT(ours.da_cutoff, 1.95);
  EXPECT_GT(ours.ra_fraction, 0.6);
  EXPECT_GT(ours.da_fraction, 0.6);
  EXPECT_GE(ours.da_direct, 1.0);
  EXPECT_LT(ours.da_direct, 2.0);
  EXPECT_GT(ours.da_diffraction, 1.0);  // the ceiling ray passes the box's top edges
  const Medians paper = RunGate("static-clap-nlos-srp", Preset::kPaper, 3, 15);
  EXPECT_GT(paper.ra_fraction, 0.6);
  EXPECT_LT(paper.ra, 1.15);
  EXPECT_LT(paper.ra_cutoff, 1.00);
}

// Where every arrival passes a doorway or the corner, under the default preset both methods end
// on the edge (see LCorridorConvergesOnTheCorner). Measured 10-seed medians [IQR]:
// two-rooms-speech 4.57 [0.00] / 4.58 [0.00], l-corridor-approach 4.31 [0.12] / 4.33 [0.22];
// bounds as above. Under the paper's sum the moving robot helps DA-SSL (2.44 [0.67] against
// 4.17 [0.21] m), asserted as an improvement of at least 30 %.
TEST(AccuracyGate, DoorwayAndApproachingRobot) {
  for (const Gate& g :
       {Gate{"two-rooms-speech", 4.75, 4.75}, Gate{"l-corridor-approach", 4.70, 5.00}}) {
    SCOPED_TRACE(g.scenario);
    const Medians m = RunGate(g.scenario, Preset::kDiffloc);
    EXPECT_LT(m.ra, g.max_ra);
    EXPECT_LT(m.da, g.max_da);
    EXPECT_GT(m.ra_fraction, 0.3);
    // The doorway's edge is 4.6 m from the source: every window counts c (10-seed medians 2.00).
    if (std::string(g.scenario) == "two-rooms-speech") {
      EXPECT_GE(m.da_cutoff, 1.9);
    }
  }
  const Medians paper = RunGate("l-corridor-approach", Preset::kPaper);
  EXPECT_GT(paper.ra / paper.da - 1.0, 0.30);
}

// The other signal-level scenarios, 3 seeds each. Both presets report the bearing as a position
// in most windows; bounded as above from the measured 10-seed medians [IQR] of the paper preset's
// RA-SSL mean error, static-clap-los-srp 1.17 [0.42], static-clap-nlos-tiled-srp 0.62 [0.29],
// static-clap-nlos-furnished-srp 0.53 [0.29], and of the default preset's RA-SSL cut-off error,
// 0.80 [0.75, 0.92], 1.51 [1.28, 1.72], 1.11 [0.96, 1.29]. Speech through SRP-PHAT never passes
// E = 0.3: no estimate under either preset (first 15 s). moving-clap-srp (first 20 s; its 70 s of
// audio are the slowest thing in the suite): both presets report on part of the windows.
TEST(AccuracyGate, OtherSignalLevelScenarios) {
  for (const Gate& g : {Gate{"static-clap-los-srp", 2.45, 0, 1.3},
                        Gate{"static-clap-nlos-tiled-srp", 1.50, 0, 1.95},
                        Gate{"static-clap-nlos-furnished-srp", 1.40, 0, 1.7}}) {
    SCOPED_TRACE(g.scenario);
    const auto m = RunBothPresets(g.scenario, 3);
    std::printf("%s: paper RA %.3f m (%.0f %% of windows); diffloc cut-off RA %.3f m, DA %.3f m\n",
                g.scenario, m[0].ra, 100 * m[0].ra_fraction, m[1].ra_cutoff, m[1].da_cutoff);
    EXPECT_LT(m[0].ra, g.max_ra);
    EXPECT_GT(m[0].ra_fraction, 0.6);
    EXPECT_LT(m[1].ra_cutoff, g.max_ra_cutoff);
    EXPECT_GT(m[1].ra_fraction, 0.6);  // DA-SSL's clouds stay longer: it reports less often
  }
  const auto speech = RunBothPresets("static-speech-nlos-srp", 2, 15);
  for (const Medians& m : speech) {
    EXPECT_EQ(m.ra_fraction, 0.0);
    EXPECT_EQ(m.da_fraction, 0.0);
    EXPECT_DOUBLE_EQ(m.ra_cutoff, 2.0);  // no estimate at all: exactly c
  }
  const auto moving = RunBothPresets("moving-clap-srp", 2, 20);
  std::printf(
      "moving-clap-srp (20 s): paper RA %.3f m (%.0f %% of windows), diffloc cut-off RA "
      "%.3f m (%.0f %%)\n",
      moving[0].ra, 100 * moving[0].ra_fraction, moving[1].ra_cutoff, 100 * moving[1].ra_fraction);
  EXPECT_GT(moving[0].ra_fraction, 0.2);
  EXPECT_GT(moving[1].ra_fraction, 0.2);
  EXPECT_LT(moving[1].ra_cutoff, 2.0);
}

// The onset front end (DESIGN §6.5) with the source off the box's plane of symmetry, where an
// onset's first arrival is one path round an edge (80 % of claps). Measured 10-seed medians
// [IQR] (m) when set: RA-SSL 0.43 [0.38, 0.58] in 55 % of windows, DA-SSL 0.29 [0.26, 0.32] in
// 65 %; bounds as above. The aim, asserted: DA-SSL beats RA-SSL and reports in at least
// half of the windows. (On the plane, static-clap-nlos-onset, both sit 3 m off: the first sound
// is two simultaneous arrivals that one short frame merges into a phantom.)
// By the cut-off error (10-seed medians with sigma_axis 1.0 m: RA-SSL 0.77 [0.63, 0.89], DA-SSL
// 0.54 [0.48, 0.59]) DA-SSL wins too.
TEST(AccuracyGate, OnsetFrontEndOffThePlaneOfSymmetry) {
  const Medians m = RunGate("static-clap-nlos-offplane-onset", Preset::kDiffloc);
  std::printf(
      "static-clap-nlos-offplane-onset: median cut-off RA %.3f m, DA %.3f m; mean RA %.3f m (%.0f "
      "%%), DA %.3f m (%.0f %%)\n",
      m.ra_cutoff, m.da_cutoff, m.ra, 100 * m.ra_fraction, m.da, 100 * m.da_fraction);
  EXPECT_LT(m.ra, 1.05);
  EXPECT_LT(m.da, 0.50);
  EXPECT_LT(m.da, m.ra);
  EXPECT_GE(m.da_fraction, 0.5);
  EXPECT_LT(m.ra_cutoff, 1.55);
  EXPECT_LT(m.da_cutoff, 0.90);
  EXPECT_LT(m.da_cutoff, m.ra_cutoff);
}

}  // namespace
}  // namespace diffloc
