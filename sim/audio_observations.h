// diffloc: the signal-level front end's second half — from the array's recording to what the
// localizer reads (DESIGN §6.4, §6.5): SRP-PHAT per hop and, when on, the onset front end's
// arrivals. `simulate` runs it on the audio it renders, `doa` on a user's recording.
#pragma once

#include <vector>

#include "sim/array_signal.h"
#include "sim/mic_array.h"
#include "sim/odas_writer.h"
#include "sim/onset_front_end.h"
#include "sim/srp_phat.h"

namespace diffloc {

struct AudioObservations {
  std::vector<OdasFrame> hops;  // one per hop, time_stamp = h, directions in the array's frame
  // The onset front end's (empty when it is off): every onset with its arrivals, and one ODAS
  // object per onset with arrivals, at the hop holding it.
  std::vector<Onset> onsets;
  std::vector<OdasFrame> onset_frames;

  // The hops and the onsets' objects as one stream, in time order (InterleaveOnsetFrames).
  std::vector<OdasFrame> Frames() const;
};

// SRP-PHAT on hops 0 … hop_count − 1 of `audio` (frames ending at (h + 1)·srp.hop; samples past
// the end are zero), then the onset front end when onset.enabled. Throws InputError for invalid
// options or a channel count other than the array's.
AudioObservations ObserveAudio(const Channels& audio, double sample_rate_hz, const MicArray& array,
                               const SrpPhatOptions& srp, const OnsetOptions& onset,
                               long long hop_count);

}  // namespace diffloc
