#include "core/localizer_preset.h"

namespace diffloc {
namespace {

// The paper preset's r_0, m: DESIGN's first value (ParticleFilterOptions::r_0 says why diffloc's
// is larger).
constexpr double kPaperR0 = 0.5;

}  // namespace

std::optional<Preset> ParsePreset(const std::string& name) {
  if (name == "diffloc") return Preset::kDiffloc;
  if (name == "paper") return Preset::kPaper;
  return std::nullopt;
}

std::string PresetName(Preset preset) { return preset == Preset::kPaper ? "paper" : "diffloc"; }

const std::vector<std::string>& PresetNames() {
  static const std::vector<std::string> kNames = {"paper", "diffloc"};
  return kNames;
}

void ApplyPreset(Preset preset, LocalizerOptions* options) {
  const ParticleFilterOptions defaults;
  ParticleFilterOptions& f = options->filter;
  f.epsilon = defaults.epsilon;
  options->tracer.edge_reach_m = preset == Preset::kPaper ? 0.0 : TracerOptions{}.edge_reach_m;
  f.r_0 = preset == Preset::kPaper ? kPaperR0 : defaults.r_0;
  options->hold_s = preset == Preset::kPaper ? 0.0 : LocalizerOptions{}.hold_s;
  if (preset == Preset::kPaper) {
    f.likelihood = Likelihood::kSum;
    f.convergence = Convergence::kDet;
    f.draw = ParticleDraw::kUniform;
    f.delays = DelayUse::kOff;
    f.direction_spread = DirectionSpread::kSigmaTheta;
  } else {
    f.likelihood = Likelihood::kProduct;
    f.convergence = Convergence::kAxis;
    f.draw = ParticleDraw::kRays;
    f.delays = DelayUse::kAuto;
    f.direction_spread = defaults.direction_spread;
  }
}

LocalizerOptions PresetOptions(Preset preset) {
  LocalizerOptions options;
  ApplyPreset(preset, &options);
  return options;
}

}  // namespace diffloc
