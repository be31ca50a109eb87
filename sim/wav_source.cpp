#include "sim/wav_source.h"

#include <sndfile.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.h"

namespace diffloc {

SoundFile ReadSoundFile(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(name + ": no such file");
  SF_INFO info{};
  SNDFILE* file = sf_open(name.c_str(), SFM_READ, &info);
  if (!file) throw InputError(name + ": cannot read audio: " + sf_strerror(nullptr));
  SoundFile out;
  out.interleaved.resize(static_cast<std::size_t>(info.frames) * std::max(1, info.channels));
  const sf_count_t read = sf_readf_double(file, out.interleaved.data(), info.frames);
  sf_close(file);
  if (read <= 0 || info.channels < 1 || info.samplerate <= 0)
    throw InputError(name + ": no audio samples");
  out.channels = info.channels;
  out.sample_rate = info.samplerate;
  out.frames = read;
  out.interleaved.resize(static_cast<std::size_t>(read) * info.channels);
  return out;
}

SoundFileReader::SoundFileReader(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(name + ": no such file");
  SF_INFO info{};
  file_ = sf_open(name.c_str(), SFM_READ, &info);
  if (!file_) throw InputError(name + ": cannot read audio: " + sf_strerror(nullptr));
  channels_ = info.channels;
  sample_rate_ = info.samplerate;
  if (info.frames <= 0 || channels_ < 1 || sample_rate_ <= 0) {
    sf_close(static_cast<SNDFILE*>(file_));
    file_ = nullptr;
    throw InputError(name + ": no audio samples");
  }
}

SoundFileReader::~SoundFileReader() {
  if (file_) sf_close(static_cast<SNDFILE*>(file_));
}

std::size_t SoundFileReader::Read(std::size_t frames, std::vector<double>* out) {
  out->resize(frames * static_cast<std::size_t>(channels_));
  const sf_count_t n =
      sf_readf_double(static_cast<SNDFILE*>(file_), out->data(), static_cast<sf_count_t>(frames));
  const std::size_t got = n > 0 ? static_cast<std::size_t>(n) : 0;
  out->resize(got * static_cast<std::size_t>(channels_));
  return got;
}

MonoAudio ReadMonoAudio(const std::filesystem::path& path) {
  const std::string name = path.string();
  const SoundFile file = ReadSoundFile(path);
  MonoAudio audio;
  audio.sample_rate = file.sample_rate;
  audio.samples.resize(static_cast<std::size_t>(file.frames));
  for (long long i = 0; i < file.frames; ++i) {
    double sum = 0;
    for (int c = 0; c < file.channels; ++c)
      sum += file.interleaved[static_cast<std::size_t>(i) * file.channels + c];
    const double v = sum / file.channels;
    if (!std::isfinite(v)) throw InputError(name + ": non-finite sample");
    audio.samples[static_cast<std::size_t>(i)] = v;
  }
  return audio;
}

WavAnalysis AnalyzeWav(const std::filesystem::path& path, double dynamic_range_db) {
  return AnalyzeAudio(ReadMonoAudio(path), path.string(), dynamic_range_db);
}

WavAnalysis AnalyzeAudio(const MonoAudio& audio, const std::string& name, double dynamic_range_db) {
  const std::vector<double>& x = audio.samples;
  WavAnalysis out;
  out.sample_rate = audio.sample_rate;
  out.duration_s = static_cast<double>(x.size()) / audio.sample_rate;

  // Octave bands: a constant-peak-gain biquad band-pass (Q = √2, one octave) per centre.
  const double fs = audio.sample_rate;
  BandArray energy{};
  for (int b = 0; b < kNumBands; ++b) {
    const double f0 = kBandCentresHz[b];
    if (f0 * std::sqrt(2.0) >= 0.5 * fs) {
      energy[b] = 0;
      continue;
    }
    const double w0 = 2 * std::numbers::pi * f0 / fs, alpha = std::sin(w0) / (2 * std::sqrt(2.0));
    const double a0 = 1 + alpha;
    const double b0 = alpha / a0, b2 = -alpha / a0, a1 = -2 * std::cos(w0) / a0,
                 a2 = (1 - alpha) / a0;
    double x1 = 0, x2 = 0, y1 = 0, y2 = 0, e = 0;
    for (double s : x) {
      const double y = b0 * s + b2 * x2 - a1 * y1 - a2 * y2;
      x2 = x1;
      x1 = s;
      y2 = y1;
      y1 = y;
      e += y * y;
    }
    energy[b] = e;
  }
  const double max_energy = *std::max_element(energy.begin(), energy.end());
  if (!(max_energy > 0)) throw InputError(name + ": the signal is silent");
  for (int b = 0; b < kNumBands; ++b)
    out.profile_db[b] =
        energy[b] > 0 ? std::max(-120.0, 10 * std::log10(energy[b] / max_energy)) : -120.0;

  // Activity: 8 ms frames within the dynamic range of the loudest.
  const std::size_t frame = std::max<std::size_t>(1, static_cast<std::size_t>(0.008 * fs));
  std::vector<double> level;
  for (std::size_t i = 0; i + frame <= x.size(); i += frame) {
    double e = 0;
    for (std::size_t k = i; k < i + frame; ++k) e += x[k] * x[k];
    level.push_back(10 * std::log10(e / frame + 1e-300));
  }
  if (level.empty()) throw InputError(name + ": shorter than one 8 ms frame");
  const double loudest = *std::max_element(level.begin(), level.end());
  for (std::size_t f = 0; f < level.size(); ++f) {
    if (level[f] < loudest - dynamic_range_db) continue;
    const double t0 = static_cast<double>(f * frame) / fs,
                 t1 = static_cast<double>((f + 1) * frame) / fs;
    if (!out.active.empty() && std::abs(out.active.back().second - t0) < 1e-9) {
      out.active.back().second = t1;
    } else {
      out.active.push_back({t0, t1});
    }
  }
  return out;
}

}  // namespace diffloc
