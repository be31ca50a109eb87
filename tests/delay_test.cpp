// Delays between arrivals (DESIGN §5.5, issue 11): the reader's optional delay_ms, the merge that
// keeps paths of different lengths apart, and the delay factor's known answers in a shoebox.
#include <gtest/gtest.h>

#include <cmath>

#include "core/backward_tracer.h"
#include "core/localizer.h"
#include "scenarios/localizer_params.h"
#include "sim/geometric_front_end.h"
#include "sim/impulse_response.h"
#include "sim/source_signal.h"
#include "sim/onset_front_end.h"
#include "sim/srp_phat.h"
#include "core/error.h"
#include "core/odas_reader.h"
#include "core/particle_filter.h"
#include "scenarios/room_builder.h"
#include "sim/odas_writer.h"
#include "sim/propagation_paths.h"

namespace diffloc {
namespace {

TEST(OdasReader, ReadsOptionalDelaysAndAnyNumberOfEntries) {
  const std::string text =
      R"({"timeStamp": 3, "src": [{"x": 1, "y": 0, "z": 0, "E": 0.5}, {"x": 0, "y": 0, "z": 0, "E": 0},
                               {"x": 0, "y": 0, "z": 0, "E": 0}, {"x": 0, "y": 1, "z": 0, "E": 0.2}]}
{"timeStamp": 3, "src": [{"x": 0, "y": 1, "z": 0, "E": 0.12, "delay_ms": 0},
                         {"x": 0, "y": 0, "z": 1, "E": 0.11, "delay_ms": 4.25},
                         {"x": 1, "y": 1, "z": 0, "E": 0.15, "delay_ms": 6.5},
                         {"x": 1, "y": 0, "z": 1, "E": 0.13, "delay_ms": 9},
                         {"x": 0, "y": 1, "z": 1, "E": 0.14, "delay_ms": 12}]})";
  const std::vector<OdasHop> hops = ParseOdasSsl(text, "t.json");
  ASSERT_EQ(hops.size(), 2u);
  // The ordinary object: as ODAS output reads today (E 0.2 and the empty slots dropped).
  ASSERT_EQ(hops[0].directions.size(), 1u);
  EXPECT_FALSE(hops[0].directions[0].delay_ms);
  // The onset's object: five arrivals, kept below 0.3 (their own threshold is 0), delays read.
  ASSERT_EQ(hops[1].directions.size(), 5u);
  EXPECT_EQ(hops[1].time_stamp, 3);
  EXPECT_DOUBLE_EQ(*hops[1].directions[1].delay_ms, 4.25);
  OdasReadOptions strict;
  strict.onset_energy_threshold = 0.14;
  EXPECT_EQ(ParseOdasSsl(text, "t.json", strict)[1].directions.size(), 2u);
  for (const char* bad : {R"({"timeStamp": 1, "src": [{"x": 1, "y": 0, "z": 0, "E": 0.5, "delay_ms": -1}]})",
                          R"({"timeStamp": 1, "src": [{"x": 1, "y": 0, "z": 0, "E": 0.5, "delay_ms": "4"}]})",
                          R"({"timeStamp": 1, "src": [{"x": 1, "y": 0, "z": 0, "E": 0.5, "delay_ms": 5000}]})"}) {
    try {
      ParseOdasSsl(bad, "bad.json");
      FAIL() << "accepted " << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("bad.json:1: \"delay_ms\""), std::string::npos)
          << e.what();
    }
  }
}

TEST(OdasWriter, OnsetObjectsListTheirArrivalsWithDelaysAndRoundTrip) {
  OdasFrame hop{7, {{Vec3::UnitX(), 0.8, std::nullopt}}, false};
  OdasFrame onset{7, {{Vec3::UnitY(), 0.1, 0.0}, {Vec3::UnitZ(), 0.12, 3.4567}}, true};
  const std::string text = WriteOdasSsl({hop, onset}, 4);
  const std::vector<OdasHop> read = ParseOdasSsl(text, "w.json");
  ASSERT_EQ(read.size(), 2u);
  EXPECT_EQ(read[0].directions.size(), 1u);
  ASSERT_EQ(read[1].directions.size(), 2u);
  EXPECT_NEAR(*read[1].directions[1].delay_ms, 3.457, 1e-9);  // written to the microsecond
  EXPECT_EQ(text.find("delay_ms"), text.find("\n") + text.substr(text.find("\n")).find("delay_ms"))
      << "the ordinary hop carries no delay";
}

TEST(BackwardTracer, DirectionsWithDelaysFarApartStayTwoArrivals) {
  BoxRoom room;
  room.size = Vec3(6, 5, 3);
  const Mesh mesh = BuildRoomMesh(room);
  BackwardTracer tracer(mesh, TracerOptions{});
  const Vec3 u = Vec3(1, 0.2, 0).normalized(), v = Vec3(1, 0.25, 0).normalized();  // 2.7° apart
  std::vector<int> of;
  EXPECT_EQ(tracer.MergeArrivals({{u, 1.0}, {v, 0.9}}, &of).size(), 1u);
  EXPECT_EQ(of, (std::vector<int>{0, 0}));
  EXPECT_EQ(tracer.MergeArrivals({{u, 1.0, 0.0, 0}, {v, 0.9, 0.5, 0}}).size(), 1u);  // 0.5 ms
  EXPECT_EQ(tracer.MergeArrivals({{u, 1.0, 0.0, 0}, {v, 0.9, 3.0, 0}}, &of).size(), 2u);
  EXPECT_EQ(of, (std::vector<int>{0, 1}));
}

// A shoebox with its direct path and six first-order reflections, traced back from the array,
// and their true delays after the direct sound as one burst.
struct Shoebox {
  Mesh mesh;
  Vec3 S = Vec3(4.5, 3.5, 1.2), R = Vec3(1.5, 1.5, 0.8);
  std::vector<RayPathTree> trees;
  BurstDelays burst;
};

Shoebox MakeShoebox() {
  Shoebox b;
  BoxRoom room;
  room.size = Vec3(6, 5, 3);
  b.mesh = BuildRoomMesh(room);
  PathOptions po;
  po.max_order = 1;
  const auto paths = PathFinder(b.mesh, po).Find(b.S, b.R);
  double direct = 1e9;
  for (const PropagationPath& p : paths) direct = std::min(direct, p.delay_s);
  std::vector<WorldDirection> directions;
  for (const PropagationPath& p : paths)
    directions.push_back({p.arrival_dir, 1.0, (p.delay_s - direct) * 1e3, 0});
  TracerOptions to;
  to.N_d = 0;
  to.max_order = 1;
  BackwardTracer tracer(b.mesh, to);
  std::vector<int> tree_of;
  b.trees = tracer.Trace(b.R, directions, nullptr, &tree_of);
  for (std::size_t i = 0; i < directions.size(); ++i)
    if (tree_of[i] >= 0) b.burst.arrivals.push_back({tree_of[i], *directions[i].delay_ms * 1e-3});
  return b;
}

TEST(ParticleFilter, DelayFactorIsFullAtTheSourceAndLowerElsewhere) {
  const Shoebox b = MakeShoebox();
  ASSERT_EQ(b.burst.arrivals.size(), 7u);
  ParticleFilterOptions o;
  o.speed_of_sound = 343.0;  // the path finder's default speed of sound
  ParticleFilter filter(b.mesh.Bounds(), std::make_shared<RayCaster>(b.mesh), o, 1);
  // At the source every tree passes through it and every residual vanishes: Σ_n 1 · log(1 + ε_τ).
  const double full = 7 * std::log(1 + o.epsilon_tau);
  EXPECT_NEAR(filter.DelayLogFactor(b.S, b.trees, {b.burst}), full, 0.02 * full);
  // Delays that fit no point: every arrival 2 ms later than the last one's.
  BurstDelays wrong = b.burst;
  for (std::size_t i = 0; i < wrong.arrivals.size(); ++i) wrong.arrivals[i].tau_s = 2e-3 * i;
  EXPECT_LT(filter.DelayLogFactor(b.S, b.trees, {wrong}), 0.0);
  // One burst with one delay carries no information; delays off: nothing.
  BurstDelays one{{b.burst.arrivals.front()}};
  EXPECT_EQ(filter.DelayLogFactor(b.S, b.trees, {one}), 0.0);
  ParticleFilterOptions off = o;
  off.delays = DelayUse::kOff;
  ParticleFilter without(b.mesh.Bounds(), std::make_shared<RayCaster>(b.mesh), off, 1);
  EXPECT_EQ(without.DelayLogFactor(b.S, b.trees, {b.burst}), 0.0);
  // The weight multiplies in the factor.
  EXPECT_NEAR(std::log(filter.Weight(b.S, b.trees, {b.burst}) / filter.Weight(b.S, b.trees)),
              filter.DelayLogFactor(b.S, b.trees, {b.burst}), 1e-9);
}

}  // namespace
}  // namespace diffloc

namespace diffloc {
namespace {

// Every options struct is valid as constructed, and a bad value in a parameter file is named as
// it is written there, with its value (issue 14, item 3).
TEST(Options, DefaultsAreValidAndMessagesNameTheKeyAndValue) {
  std::string why;
  EXPECT_TRUE(TracerOptions{}.IsValid(&why)) << why;
  EXPECT_TRUE(ParticleFilterOptions{}.IsValid(&why)) << why;
  EXPECT_TRUE(WedgeOptions{}.IsValid(&why)) << why;
  EXPECT_TRUE(LocalizerOptions{}.IsValid(&why)) << why;
  EXPECT_TRUE(OdasReadOptions{}.IsValid(&why)) << why;
  EXPECT_TRUE(OnsetOptions{}.IsValid(&why)) << why;
  EXPECT_TRUE(SrpPhatOptions{}.IsValid(&why)) << why;
  EXPECT_TRUE(GeometricFrontEndOptions{}.IsValid(&why)) << why;
  EXPECT_TRUE(FrontEndCommon{}.IsValid(&why)) << why;
  EXPECT_TRUE(ImpulseResponseOptions{}.IsValid(&why)) << why;
  EXPECT_TRUE(ActivityOptions{}.IsValid(&why)) << why;
  EXPECT_TRUE(ReconstructionOptions{}.IsValid(&why)) << why;
  // The scenario structs name their YAML keys too.
  OnsetOptions onset;
  onset.backtrack_db = 20;
  EXPECT_FALSE(onset.IsValid(&why));
  EXPECT_EQ(why, "backtrack_db = 20: must be in [0, 10]");
  SrpPhatOptions srp;
  srp.frame = 500;
  EXPECT_FALSE(srp.IsValid(&why));
  EXPECT_EQ(why, "frame = 500: must be a power of two in [64, 8192]");
  GeometricFrontEndOptions geometric;
  geometric.spurious_rate = 2;
  EXPECT_FALSE(geometric.IsValid(&why));
  EXPECT_EQ(why, "spurious_rate = 2: must be in [0, 1]");
  for (const auto& [text, message] : std::vector<std::pair<std::string, std::string>>{
           {"theta_merge_deg: 120", "theta_merge_deg = 120: must be in [0, 90)"},
           {"sigma_axis: -1", "sigma_axis = -1: must be positive"},
           {"min_wedge_length_m: -0.1", "min_wedge_length_m = -0.1: must be non-negative"},
           {"v_th: 0", "v_th = 0: must be in (0, 1]"},
           {"window_s: 0", "window_s = 0: must be positive"},
           {"sigma_tau_ms: 0", "sigma_tau_ms = 0: must be in (0, 100]"}}) {
    LocalizerOptions o;
    OdasReadOptions odas;
    try {
      ParseLocalizerParams(text, "p.yaml", &o, &odas);
      FAIL() << "accepted " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("p.yaml: " + message), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace diffloc
