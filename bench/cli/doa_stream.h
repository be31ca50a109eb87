// diffloc: `doa` hop by hop — a raw PCM stream (`doa --stream`) or a sound file read in blocks —
// for the front ends that hear a hop from its own frame (srp-phat, gcc-phat, sim/hop_stream.h).
// Memory holds a frame and a block, whatever the recording's length.
#pragma once

#include <functional>
#include <ostream>
#include <string>

#include "sim/front_end.h"

namespace diffloc {

// Each hop's ODAS SSL object, as WriteOdasSsl writes it, as soon as it is known.
using HopTextSink = std::function<void(const std::string&)>;

// Decodes interleaved little-endian PCM — `format` s16, s32 or f32, `channels` per frame, at the
// front end's rate — from `source` ("-", a growing file, tcp://HOST:PORT; bench/cli/byte_stream.h)
// and hears it with `kind`. Returns the hops written. Throws InputError for a channel count other
// than the array's, an unknown format or a non-finite f32 sample (naming its frame).
long long HearRawStream(const std::string& source, const std::string& format, int channels,
                        double idle_s, const std::string& kind, const FrontEndContext& context,
                        const HopTextSink& write, std::ostream& notes);

// The sound file `path` in blocks, when it is at the front end's rate (returns false, having
// written nothing, when it is not: it must then be resampled whole). With ReadArrayRecording's
// checks: the array's channel count, finite samples, not silent (a silent file throws after
// its hops were written: give `write` a file written atomically). *hops counts them.
bool HearSoundFileInBlocks(const std::string& path, const std::string& kind,
                           const FrontEndContext& context, const HopTextSink& write,
                           long long* hops);

}  // namespace diffloc
