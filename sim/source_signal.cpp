#include "sim/source_signal.h"
#include "core/error.h"
#include "core/option_check.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace diffloc {

BandArray SignalClass::Weights() const {
  BandArray w;
  double sum = 0;
  for (int b = 0; b < kNumBands; ++b) sum += (w[b] = std::pow(10.0, profile_db[b] / 10.0));
  for (double& x : w) x /= sum;
  return w;
}

bool FindSignalClass(const std::string& name, SignalClass* out) {
  //                                      63    125   250   500   1k    2k    4k    8k
  if (name == "clap") {
    *out = {"clap", {-30, -24, -17, -10, -4, 0, -3, -10}, 95.0, SignalKind::kClap};
    return true;
  }
  if (name == "speech_male") {
    *out = {"speech_male", {-12, -4, 0, -3, -9, -15, -21, -28}, 62.0, SignalKind::kSpeechMale};
    return true;
  }
  if (name == "speech_female") {
    *out = {"speech_female", {-24, -14, -3, 0, -7, -13, -19, -26}, 60.0, SignalKind::kSpeechFemale};
    return true;
  }
  return false;
}

std::vector<std::string> SignalClassNames() { return {"clap", "speech_male", "speech_female"}; }

bool ActivityOptions::IsValid(std::string* error) const {
  // Named as in a scenario's source.activity.
  const OptionCheck c(error);
  return c.Positive("clap_period_s", clap_period_s) &&
         c.InRange("clap_burst_s", clap_burst_s, 0, clap_period_s, true) &&
         c.InRange("clap_jitter_s", clap_jitter_s, 0, 0.25 * (clap_period_s - clap_burst_s)) &&
         c.NonNegative("start_s", start_s) && c.Positive("talk_min_s", talk_min_s) &&
         c.InRange("talk_max_s", talk_max_s, talk_min_s, 1e9) &&
         c.Positive("pause_min_s", pause_min_s) &&
         c.InRange("pause_max_s", pause_max_s, pause_min_s, 1e9);
}

Activity::Activity(SignalKind kind, double duration_s, const ActivityOptions& options,
                   std::uint64_t seed) {
  if (kind == SignalKind::kClap) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> jitter(-options.clap_jitter_s, options.clap_jitter_s);
    for (double beat = options.start_s; beat < duration_s; beat += options.clap_period_s) {
      const double t = std::max(0.0, beat + (options.clap_jitter_s > 0 ? jitter(rng) : 0.0));
      if (t < duration_s) intervals_.push_back({t, std::min(duration_s, t + options.clap_burst_s)});
    }
  } else if (IsSpeech(kind)) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> talk(options.talk_min_s, options.talk_max_s);
    std::uniform_real_distribution<double> pause(options.pause_min_s, options.pause_max_s);
    for (double t = options.start_s; t < duration_s;) {
      const double end = std::min(duration_s, t + talk(rng));
      intervals_.push_back({t, end});
      t = end + pause(rng);
    }
  } else {
    intervals_.push_back({0.0, duration_s});
  }
}

Activity::Activity(const std::vector<std::pair<double, double>>& recording, double period_s,
                   double duration_s) {
  if (!(period_s > 0)) return;
  for (double offset = 0; offset < duration_s; offset += period_s)
    for (const auto& [a, b] : recording)
      if (offset + a < duration_s)
        intervals_.push_back({offset + a, std::min(duration_s, offset + b)});
}

bool Activity::Active(double t) const {
  auto it =
      std::upper_bound(intervals_.begin(), intervals_.end(), t,
                       [](double x, const std::pair<double, double>& iv) { return x < iv.first; });
  if (it == intervals_.begin()) return false;
  --it;
  return t >= it->first && t < it->second;
}

}  // namespace diffloc
