// diffloc: a recorded source signal (WAV) as the geometric front end needs it — its band energy
// profile and when it sounds (DESIGN §6.3).
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/bands.h"

namespace diffloc {

// A recording mixed down to one channel (the mean of its channels).
struct MonoAudio {
  std::vector<double> samples;
  int sample_rate = 0;
};

// Every channel of a sound file as libsndfile reads it: frames of `channels` interleaved samples.
struct SoundFile {
  std::vector<double> interleaved;
  int channels = 0;
  int sample_rate = 0;
  long long frames = 0;
};

// Reads any format libsndfile reads. Throws InputError naming the file for a missing, unreadable
// or empty file.
SoundFile ReadSoundFile(const std::filesystem::path& path);

// A sound file read in blocks, for recordings too long to hold (`diffloc doa` on an hour of a
// robot's log). Throws InputError naming the file for a missing or unreadable one.
class SoundFileReader {
 public:
  explicit SoundFileReader(const std::filesystem::path& path);
  ~SoundFileReader();
  SoundFileReader(const SoundFileReader&) = delete;
  SoundFileReader& operator=(const SoundFileReader&) = delete;

  int channels() const { return channels_; }
  int sample_rate() const { return sample_rate_; }
  // Up to `frames` frames, interleaved, into *out (resized); 0 at the end.
  std::size_t Read(std::size_t frames, std::vector<double>* out);

 private:
  void* file_ = nullptr;  // SNDFILE
  int channels_ = 0, sample_rate_ = 0;
};

// Reads any format libsndfile reads. Throws InputError naming the file for a missing,
// unreadable or empty file, or a non-finite sample.
MonoAudio ReadMonoAudio(const std::filesystem::path& path);

struct WavAnalysis {
  BandArray profile_db{};  // octave-band energy relative to the strongest band (dB)
  // Intervals [start, end) in seconds over the file where the signal sounds: 8 ms frames whose
  // level is within `dynamic_range_db` of the loudest frame.
  std::vector<std::pair<double, double>> active;
  double duration_s = 0;
  int sample_rate = 0;
};

// Reads any format libsndfile reads (channels are averaged), filters it into the 8 octave bands
// (second-order band-pass per band; bands at or above Nyquist get −120 dB) and finds its active
// frames. Throws InputError naming the file for a missing, unreadable, empty or silent file.
WavAnalysis AnalyzeWav(const std::filesystem::path& path, double dynamic_range_db = 30.0);
// The same for audio already read; `name` names it in errors.
WavAnalysis AnalyzeAudio(const MonoAudio& audio, const std::string& name,
                         double dynamic_range_db = 30.0);

}  // namespace diffloc
