// The localizer's parameter file (scenarios/localizer_params.cpp): a bad value is named as it is
// written there, with its value (issue 14, item 3).
#include "scenarios/localizer_params.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "scenarios/localizer_preset.h"

namespace diffloc {
namespace {

TEST(LocalizerParams, BadValuesNameTheKeyAndValue) {
  for (const auto& [text, message] : std::vector<std::pair<std::string, std::string>>{
           {"theta_merge_deg: 120", "theta_merge_deg = 120: must be in [0, 90)"},
           {"sigma_axis: -1", "sigma_axis = -1: must be positive"},
           {"min_wedge_length_m: -0.1", "min_wedge_length_m = -0.1: must be non-negative"},
           {"v_th: 0", "v_th = 0: must be in (0, 1]"},
           {"window_s: 0", "window_s = 0: must be positive"},
           {"sigma_tau_ms: 0", "sigma_tau_ms = 0: must be in (0, 100]"},
           {"forward_max_order: 9", "forward_max_order = 9: must be in [0, 4]"},
           {"forward_hop_frame_ms: 0", "forward_hop_frame_ms = 0: must be in (0, 1000]"}}) {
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

// The forward scoring's keys (DESIGN §5.6) reach ForwardOptions; a name that is not a choice is
// named with the choices.
TEST(LocalizerParams, ForwardScoringKeys) {
  LocalizerOptions o;
  OdasReadOptions odas;
  ParseLocalizerParams(
      "likelihood: hybrid\nforward_max_diffractions: 2\nforward_delay_reference: heard\n"
      "forward_onset_frame_ms: 1\n",
      "p.yaml", &o, &odas);
  EXPECT_EQ(o.filter.likelihood, Likelihood::kHybrid);
  EXPECT_EQ(o.forward.max_diffractions, 2);
  EXPECT_TRUE(o.forward.reference_heard_first);
  EXPECT_DOUBLE_EQ(o.forward.onset_frame_ms, 1.0);
  try {
    ParseLocalizerParams("forward_delay_reference: later\n", "p.yaml", &o, &odas);
    FAIL() << "accepted 'later'";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("forward_delay_reference"), std::string::npos) << what;
    EXPECT_NE(what.find("heard"), std::string::npos) << what;
  }
}

// A file's keys override its preset; the preset given by the caller overrides the file's.
TEST(LocalizerParams, KeysOverrideThePresetAndUnknownKeysNameTheirLine) {
  LocalizerOptions o;
  OdasReadOptions odas;
  ParseLocalizerParams("preset: paper\nN_d: 7\n", "p.yaml", &o, &odas);
  EXPECT_EQ(o.tracer.N_d, 7);
  EXPECT_EQ(o.filter.likelihood, PresetOptions(Preset::kPaper).filter.likelihood);
  ParseLocalizerParams("preset: paper\n", "p.yaml", &o, &odas, Preset::kDiffloc);
  EXPECT_EQ(o.filter.likelihood, PresetOptions(Preset::kDiffloc).filter.likelihood);
  EXPECT_NE(PresetOptions(Preset::kPaper).filter.likelihood,
            PresetOptions(Preset::kDiffloc).filter.likelihood);
  try {
    ParseLocalizerParams("N_d: 3\nfrobnicate: 1\n", "p.yaml", &o, &odas);
    FAIL() << "accepted an unknown key";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("p.yaml:2: frobnicate"), std::string::npos) << e.what();
  }
}

// The resolved parameter file stands alone: read over the other preset, it gives the same options
// back (every key written, each in a form that reads back exactly), with non-default values too.
TEST(LocalizerParams, TheResolvedFileReadsBackToTheSameOptionsOverEitherPreset) {
  for (const Preset preset : {Preset::kDiffloc, Preset::kPaper}) {
    LocalizerOptions o;
    OdasReadOptions odas;
    ApplyPreset(preset, &o);
    ParseLocalizerParams(
        "sigma_axis: 0.7\ndirection_spread: widened\nkeller_cone: false\n"
        "speed_of_sound: 343.7\nforward_delay_reference: heard\n",
        "p.yaml", &o, &odas);
    const std::string yaml = LocalizerParamsToYaml(o, odas);
    for (const std::string& name : LocalizerParamNames()) {
      if (name != "preset") {
        EXPECT_NE(yaml.find("\n" + name + ": "), std::string::npos) << name;
      }
    }
    LocalizerOptions back;
    OdasReadOptions odas_back;
    ApplyPreset(preset == Preset::kPaper ? Preset::kDiffloc : Preset::kPaper, &back);
    ParseLocalizerParams(yaml, "resolved.yaml", &back, &odas_back);
    EXPECT_EQ(LocalizerParamsToYaml(back, odas_back), yaml);
    EXPECT_EQ(back.filter.sigma_axis, 0.7);
    EXPECT_EQ(back.filter.speed_of_sound, 343.7);
    EXPECT_FALSE(back.tracer.keller_cone);
    EXPECT_EQ(back.filter.likelihood, o.filter.likelihood);
    EXPECT_EQ(back.tracer.edge_reach_m, o.tracer.edge_reach_m);
  }
}

}  // namespace
}  // namespace diffloc
