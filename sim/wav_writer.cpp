#include "sim/wav_writer.h"

#include <sndfile.h>

#include <vector>

#include "core/error.h"

namespace diffloc {

void WriteMultichannelWav(const std::filesystem::path& path, const Channels& channels,
                          int sample_rate_hz) {
  const std::string name = path.string();
  if (channels.empty()) throw InputError(name + ": no channels to write");
  const std::size_t frames = channels.front().size();
  for (const auto& c : channels)
    if (c.size() != frames) throw InputError(name + ": channels differ in length");
  const std::filesystem::path temporary = path.string() + ".tmp";
  SF_INFO info{};
  info.samplerate = sample_rate_hz;
  info.channels = static_cast<int>(channels.size());
  info.format = SF_FORMAT_WAV | SF_FORMAT_FLOAT;
  SNDFILE* file = sf_open(temporary.string().c_str(), SFM_WRITE, &info);
  if (!file) throw InputError(name + ": cannot write audio: " + sf_strerror(nullptr));
  std::vector<float> block;
  constexpr std::size_t kBlock = 4096;
  bool ok = true;
  for (std::size_t start = 0; start < frames && ok; start += kBlock) {
    const std::size_t count = std::min(kBlock, frames - start);
    block.resize(count * channels.size());
    for (std::size_t i = 0; i < count; ++i)
      for (std::size_t c = 0; c < channels.size(); ++c)
        block[i * channels.size() + c] = static_cast<float>(channels[c][start + i]);
    ok = sf_writef_float(file, block.data(), static_cast<sf_count_t>(count)) ==
         static_cast<sf_count_t>(count);
  }
  ok = (sf_close(file) == 0) && ok;
  std::error_code ec;
  if (ok) std::filesystem::rename(temporary, path, ec);
  if (!ok || ec) {
    std::filesystem::remove(temporary, ec);
    throw InputError(name + ": writing the audio failed");
  }
}

}  // namespace diffloc
