// The localizer's presets (scenarios/localizer_preset.cpp, docs/design.md §5.2): built-in parameter
// files, each setting its keys and nothing else; the diffloc preset is the defaults; the names
// round-trip.
#include "scenarios/localizer_preset.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/odas_reader.h"
#include "scenarios/localizer_params.h"

namespace diffloc {
namespace {

TEST(LocalizerPreset, PaperAndDifflocSetTheirKeysAndOnlyThose) {
  // Each preset's documented values (scenarios/presets/*.yaml, docs/design.md §5.2).
  struct Expected {
    Preset preset;
    Likelihood likelihood;
    Convergence convergence;
    ParticleDraw draw;
    DelayUse delays;
    double edge_reach_m, r_0, hold_s;
  };
  for (const Expected& e : {Expected{Preset::kPaper, Likelihood::kSum, Convergence::kDet,
                                     ParticleDraw::kUniform, DelayUse::kOff, 0.0, 0.5, 0.0},
                            Expected{Preset::kDiffloc, Likelihood::kProduct, Convergence::kAxis,
                                     ParticleDraw::kRays, DelayUse::kAuto, 1.0, 1.0, 2.0}}) {
    SCOPED_TRACE(PresetName(e.preset));
    const LocalizerOptions o = PresetOptions(e.preset);
    EXPECT_EQ(o.filter.likelihood, e.likelihood);
    EXPECT_EQ(o.filter.convergence, e.convergence);
    EXPECT_EQ(o.filter.draw, e.draw);
    EXPECT_EQ(o.filter.delays, e.delays);
    EXPECT_EQ(o.tracer.edge_reach_m, e.edge_reach_m);
    EXPECT_EQ(o.filter.r_0, e.r_0);
    EXPECT_EQ(o.hold_s, e.hold_s);
  }
  const LocalizerOptions paper = PresetOptions(Preset::kPaper);
  const LocalizerOptions ours = PresetOptions(Preset::kDiffloc);
  // The default options are the diffloc preset's.
  EXPECT_EQ(LocalizerOptions{}.tracer.edge_reach_m, ours.tracer.edge_reach_m);
  EXPECT_EQ(LocalizerOptions{}.filter.r_0, ours.filter.r_0);
  // A key outside the preset keeps the caller's value.
  LocalizerOptions custom;
  custom.filter.N_p = 123;
  custom.tracer.N_d = 2;
  custom.tracer.edge_reach_m = 0.3;
  custom.filter.r_0 = 2.0;
  ApplyPreset(Preset::kPaper, &custom);
  EXPECT_EQ(custom.tracer.edge_reach_m, 0.0);  // preset keys
  EXPECT_EQ(custom.filter.r_0, 0.5);
  EXPECT_EQ(custom.filter.N_p, 123);
  EXPECT_EQ(custom.tracer.N_d, 2);
  EXPECT_EQ(custom.filter.likelihood, Likelihood::kSum);
  std::string why;
  EXPECT_TRUE(paper.IsValid(&why)) << why;
  EXPECT_TRUE(ours.IsValid(&why)) << why;
}

TEST(LocalizerPreset, TheDifflocPresetIsTheDefaultsAndBothSetTheSameLocalizerKeys) {
  const OdasReadOptions odas;
  EXPECT_EQ(LocalizerParamsToYaml(PresetOptions(Preset::kDiffloc), odas),
            LocalizerParamsToYaml(LocalizerOptions{}, odas));
  EXPECT_NE(LocalizerParamsToYaml(PresetOptions(Preset::kPaper), odas),
            LocalizerParamsToYaml(LocalizerOptions{}, odas));
  // The same keys, so that either preset undoes the other entirely.
  EXPECT_EQ(PresetKeys(Preset::kPaper), PresetKeys(Preset::kDiffloc));
  EXPECT_GE(PresetKeys(Preset::kPaper).size(), 8u);
  for (const Preset preset : {Preset::kPaper, Preset::kDiffloc}) {
    // Every key is a localizer key, none an ODAS reader's: applying the file leaves odas alone.
    LocalizerOptions o;
    OdasReadOptions d;
    d.energy_threshold = 0.77;
    ApplyLocalizerKeys(PresetFileText(preset), PresetName(preset), &o, &d);
    EXPECT_EQ(d.energy_threshold, 0.77) << PresetName(preset);
    EXPECT_EQ(LocalizerParamsToYaml(o, odas), LocalizerParamsToYaml(PresetOptions(preset), odas));
    const LocalizerOptions other =
        PresetOptions(preset == Preset::kPaper ? Preset::kDiffloc : Preset::kPaper);
    LocalizerOptions back = other;
    ApplyPreset(preset, &back);
    EXPECT_EQ(LocalizerParamsToYaml(back, odas),
              LocalizerParamsToYaml(PresetOptions(preset), odas));
  }
}

TEST(LocalizerPreset, APresetFileMayNotNameAPresetOrAnUnknownKey) {
  LocalizerOptions o;
  OdasReadOptions d;
  EXPECT_THROW(ApplyLocalizerKeys("preset: paper\n", "p.yaml", &o, &d), InputError);
  EXPECT_THROW(ApplyLocalizerKeys("likelihod: sum\n", "p.yaml", &o, &d), InputError);
}

TEST(LocalizerPreset, NamesRoundTripAndOthersAreRefused) {
  ASSERT_EQ(PresetNames().size(), 2u);
  for (const std::string& name : PresetNames()) {
    const auto preset = ParsePreset(name);
    ASSERT_TRUE(preset.has_value()) << name;
    EXPECT_EQ(PresetName(*preset), name);
  }
  EXPECT_FALSE(ParsePreset("Paper").has_value());
  EXPECT_FALSE(ParsePreset("").has_value());
}

}  // namespace
}  // namespace diffloc
