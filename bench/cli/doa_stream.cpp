#include "bench/cli/doa_stream.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "bench/cli/byte_stream.h"
#include "core/error.h"
#include "sim/array_recording.h"
#include "sim/hop_stream.h"
#include "sim/odas_writer.h"
#include "sim/wav_source.h"

namespace diffloc {
long long HearRawStream(const std::string& source, const std::string& format, int channels,
                        double idle_s, const std::string& kind, const FrontEndContext& context,
                        const HopTextSink& write, std::ostream& notes) {
  RecordingChecks checks("--audio " + source);
  RecordingChecks("--channels").CheckChannels(channels, context.array.size());
  const int width = format == "s16" ? 2 : (format == "s32" || format == "f32") ? 4 : 0;
  if (width == 0) throw InputError("--format " + format + ": expected s16, s32 or f32");
  const int slots = context.srp.max_directions;
  HopStream stream(kind, context, [&](const OdasFrame& f) { write(WriteOdasSsl({f}, slots)); });
  const std::size_t frame_bytes = static_cast<std::size_t>(width) * channels;
  std::string pending;  // a frame's bytes split across reads
  std::vector<double> samples;
  const auto decode = [&](std::string_view bytes) {
    pending.append(bytes);
    const std::size_t frames = pending.size() / frame_bytes;
    samples.resize(frames * channels);
    for (std::size_t i = 0; i < frames * channels; ++i) {
      const char* p = pending.data() + i * width;
      if (format == "s16") {
        std::int16_t v;
        std::memcpy(&v, p, 2);
        samples[i] = v / 32768.0;
      } else if (format == "s32") {
        std::int32_t v;
        std::memcpy(&v, p, 4);
        samples[i] = v / 2147483648.0;
      } else {
        float v;
        std::memcpy(&v, p, 4);
        samples[i] = v;
      }
    }
    pending.erase(0, frames * frame_bytes);
    checks.Samples(samples.data(), frames, channels);  // finite (silence is no error in a stream)
    stream.Feed(samples.data(), frames);
  };
  ReadByteStream("--audio", source, idle_s, {decode, [] {}, {}}, notes);
  if (!pending.empty())
    notes << "doa: " << pending.size() << " bytes at the end are less than one frame; dropped\n";
  return stream.hops();
}

bool HearSoundFileInBlocks(const std::string& path, const std::string& kind,
                           const FrontEndContext& context, const HopTextSink& write,
                           long long* hops) {
  SoundFileReader file(path);
  RecordingChecks checks(path);
  checks.CheckChannels(file.channels(), context.array.size());
  checks.CheckRate(file.sample_rate());
  if (file.sample_rate() != std::lround(context.sample_rate_hz)) return false;
  const int slots = context.srp.max_directions;
  HopStream stream(kind, context, [&](const OdasFrame& f) { write(WriteOdasSsl({f}, slots)); });
  std::vector<double> block;
  for (std::size_t got; (got = file.Read(1 << 14, &block)) > 0;) {
    checks.Samples(block.data(), got, file.channels());
    stream.Feed(block.data(), got);
  }
  checks.CheckNotSilent();
  *hops = stream.hops();
  return true;
}

}  // namespace diffloc
