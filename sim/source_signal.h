// diffloc: source signal classes — band energy profiles and activity patterns (DESIGN §6.3).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/bands.h"

namespace diffloc {

// Which waveform and activity a source has: a clap (bursts), male or female speech (talk
// spurts), or a recording (its own waveform and active intervals).
enum class SignalKind { kClap, kSpeechMale, kSpeechFemale, kRecording };

inline bool IsSpeech(SignalKind kind) {
  return kind == SignalKind::kSpeechMale || kind == SignalKind::kSpeechFemale;
}

// What a source emits, as the geometric front end needs it.
struct SignalClass {
  std::string name;
  // Relative band energy (dB, 0 at the strongest band).
  BandArray profile_db{};
  // Equivalent sound pressure level at 1 m while active (dB SPL, all bands).
  double level_db = 0;
  SignalKind kind = SignalKind::kClap;

  // Band weights w_b = 10^(profile_db/10), normalised to sum 1.
  BandArray Weights() const;
};

// `clap`: energy centred on the 2 kHz band (a hand clap's spectrum peaks around 2–2.5 kHz,
// as the paper states), 95 dB SPL at 1 m over its 60 ms burst (a firm clap peaks above 100 dB).
// `speech_male`: the long-term spectrum of male speech (most energy 100–700 Hz, falling about
// 6 dB per octave above 500 Hz), 62 dB SPL at 1 m (normal vocal effort, ANSI S3.5-1997).
// `speech_female`: the long-term spectrum of female speech (less below 250 Hz, where a female
// voice has no fundamental, its peak in the 500 Hz band), 60 dB SPL at 1 m (ANSI S3.5's normal
// effort is about 2 dB lower for women).
// Returns false for an unknown name.
bool FindSignalClass(const std::string& name, SignalClass* out);
std::vector<std::string> SignalClassNames();

// Intervals [start, end) in seconds during which the source sounds.
struct ActivityOptions {
  // Claps: one burst every period, lasting `burst`; the first at `start`.
  double clap_period_s = 1.0;
  double clap_burst_s = 0.06;
  // A person does not clap like a metronome: each onset moves by a uniform draw in ±jitter
  // (tapping studies put the spread of a steady 1 Hz beat at tens of milliseconds). It also keeps
  // onsets from locking to the 8 ms analysis hops. At most a quarter of the gap between bursts.
  double clap_jitter_s = 0.03;
  double start_s = 0.5;
  // Speech: talk spurts and pauses, each uniform in its range (conversational turn-taking).
  double talk_min_s = 1.0, talk_max_s = 3.0;
  double pause_min_s = 0.3, pause_max_s = 1.0;

  bool IsValid(std::string* error) const;
};

class Activity {
 public:
  // Clap bursts, or speech spurts drawn from `seed`; a recording's kind sounds throughout (its
  // own intervals come from the other constructor).
  Activity(SignalKind kind, double duration_s, const ActivityOptions& options, std::uint64_t seed);
  // A recording's active intervals over `period_s` seconds, repeated to fill `duration_s`.
  Activity(const std::vector<std::pair<double, double>>& recording, double period_s,
           double duration_s);
  bool Active(double t) const;
  const std::vector<std::pair<double, double>>& intervals() const { return intervals_; }

 private:
  std::vector<std::pair<double, double>> intervals_;
};

}  // namespace diffloc
