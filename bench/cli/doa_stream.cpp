#include "bench/cli/doa_stream.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "bench/cli/byte_stream.h"
#include "core/error.h"
#include "sim/hop_stream.h"
#include "sim/odas_writer.h"
#include "sim/wav_source.h"

namespace diffloc {
namespace {

std::string ChannelMessage(const std::string& what, int channels, int microphones) {
  return what + ": " + std::to_string(channels) + " channels, but the array has " +
         std::to_string(microphones) + " microphones";
}

}  // namespace

long long HearRawStream(const std::string& source, const std::string& format, int channels,
                        double idle_s, const std::string& kind, const FrontEndContext& context,
                        const HopTextSink& write, std::ostream& notes) {
  if (channels != context.array.size())
    throw InputError(ChannelMessage("--channels", channels, context.array.size()));
  const int width = format == "s16" ? 2 : (format == "s32" || format == "f32") ? 4 : 0;
  if (width == 0) throw InputError("--format " + format + ": expected s16, s32 or f32");
  const int slots = context.srp.max_directions;
  HopStream stream(kind, context, [&](const OdasFrame& f) { write(WriteOdasSsl({f}, slots)); });
  const std::size_t frame_bytes = static_cast<std::size_t>(width) * channels;
  std::string pending;  // a frame's bytes split across reads
  std::vector<double> samples;
  long long frame_index = 0;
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
        if (!std::isfinite(v))
          throw InputError("--audio " + source + ": non-finite sample at frame " +
                           std::to_string(frame_index + static_cast<long long>(i) / channels));
        samples[i] = v;
      }
    }
    pending.erase(0, frames * frame_bytes);
    frame_index += static_cast<long long>(frames);
    stream.Feed(samples.data(), frames);
  };
  ReadByteStream("--audio", source, idle_s, {decode, [] {}}, notes);
  if (!pending.empty())
    notes << "doa: " << pending.size() << " bytes at the end are less than one frame; dropped\n";
  return stream.hops();
}

bool HearSoundFileInBlocks(const std::string& path, const std::string& kind,
                           const FrontEndContext& context, const HopTextSink& write,
                           long long* hops) {
  SoundFileReader file(path);
  if (file.channels() != context.array.size())
    throw InputError(ChannelMessage(path, file.channels(), context.array.size()));
  if (file.sample_rate() < 8000 || file.sample_rate() > 384000)
    throw InputError(path + ": sample rate " + std::to_string(file.sample_rate()) +
                     " Hz is outside [8000, 384000]");
  if (file.sample_rate() != std::lround(context.sample_rate_hz)) return false;
  const int slots = context.srp.max_directions;
  HopStream stream(kind, context, [&](const OdasFrame& f) { write(WriteOdasSsl({f}, slots)); });
  std::vector<double> block;
  long long frame = 0;
  bool sound = false;
  for (std::size_t got; (got = file.Read(1 << 14, &block)) > 0;
       frame += static_cast<long long>(got)) {
    for (std::size_t i = 0; i < block.size(); ++i) {
      if (!std::isfinite(block[i]))
        throw InputError(path + ": non-finite sample at frame " +
                         std::to_string(frame + static_cast<long long>(i) / file.channels()));
      sound |= block[i] != 0.0;
    }
    stream.Feed(block.data(), got);
  }
  if (!sound) throw InputError(path + ": the recording is silent (every sample is zero)");
  *hops = stream.hops();
  return true;
}

}  // namespace diffloc
