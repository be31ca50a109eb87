// diffloc: the front end that hears a robot's own recording (`diffloc doa`, Python's doa), set up
// from the same `frontend:` keys a scenario takes, so that a recording can be heard as a
// simulation was.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sim/front_end.h"

namespace diffloc {

struct RecordingFrontEnd {
  std::string kind = "srp-phat";  // an audio kind of FrontEndTypes()
  // The array, speed of sound, SRP-PHAT and onset settings (hop and peaks as ODAS's by default);
  // the sample rate is the recording's (HearRecording sets it).
  FrontEndContext context;
  bool array_given = false;  // the settings named frontend.array
};

// Resolves the front end from, in order: the defaults (ODAS's frames, hop and peaks, the cube
// array), `settings` — YAML text with one `frontend:` section in a scenario's form (may be
// empty; `origin` names it) — then each of `overrides`, "KEY=VALUE" with KEY a key of that
// section ("srp.min_frequency_hz=300", "onset.floor_margin_db=6", "hop_s=0.016"; a leading
// "frontend." is allowed) and VALUE a YAML value. `kind` (from the command line) is used when the
// settings name none and must agree when they do. The speed of sound is at `temperature_c`.
// Throws InputError naming the file, line and key, or the override, for any bad value or a kind
// that does not hear audio.
RecordingFrontEnd ResolveRecordingFrontEnd(const std::string& settings, const std::string& origin,
                                           const std::vector<std::string>& overrides,
                                           const std::optional<std::string>& kind,
                                           double temperature_c);

}  // namespace diffloc
