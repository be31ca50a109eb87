#include "sim/audio_observations.h"

namespace diffloc {

std::vector<OdasFrame> AudioObservations::Frames() const {
  return InterleaveOnsetFrames(hops, onset_frames);
}

AudioObservations ObserveAudio(const Channels& audio, double sample_rate_hz, const MicArray& array,
                               const SrpPhatOptions& srp_options, const OnsetOptions& onset,
                               long long hop_count) {
  AudioObservations out;
  SrpPhat srp(array, sample_rate_hz, srp_options);
  out.hops.reserve(static_cast<std::size_t>(std::max(0LL, hop_count)));
  for (long long h = 0; h < hop_count; ++h) out.hops.push_back({h, srp.Hop(audio, h)});
  if (onset.enabled) {
    OnsetFrontEnd front_end(array, sample_rate_hz, onset, srp_options);
    out.onsets = front_end.Process(audio);
    out.onset_frames = OnsetFrontEnd::ToFrames(out.onsets, srp_options.hop);
  }
  return out;
}

}  // namespace diffloc
