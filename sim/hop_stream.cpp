#include "sim/hop_stream.h"

#include <algorithm>

#include "core/error.h"

namespace diffloc {

HopStream::HopStream(const std::string& kind, const FrontEndContext& context, HopSink on_hop)
    : on_hop_(std::move(on_hop)),
      hop_(context.srp.hop),
      frame_(context.srp.frame),
      buffer_(static_cast<std::size_t>(context.array.size())) {
  if (kind == "srp-phat")
    srp_ = std::make_unique<SrpPhat>(context.array, context.sample_rate_hz, context.srp);
  else if (kind == "gcc-phat")
    gcc_ = std::make_unique<GccPhat>(context.array, context.sample_rate_hz, context.srp);
  else
    throw InputError("front end '" + kind +
                     "' cannot hear a stream (srp-phat and gcc-phat can; the onset front end "
                     "needs the whole recording's noise floor)");
}

HopStream::~HopStream() = default;

void HopStream::Feed(const double* interleaved, std::size_t frames) {
  const std::size_t m = buffer_.size();
  for (std::size_t c = 0; c < m; ++c) {
    std::vector<double>& b = buffer_[c];
    b.reserve(b.size() + frames);
    for (std::size_t i = 0; i < frames; ++i) b.push_back(interleaved[i * m + c]);
  }
  const long long received = start_ + static_cast<long long>(buffer_.front().size());
  // Every hop whose frame now ends within the samples, as HearAudio counts them.
  while ((next_hop_ + 1) * hop_ <= received) {
    const long long local = next_hop_ - start_ / hop_;  // the hop in the buffer's own counting
    const std::vector<ObservedDirection> d =
        srp_ ? srp_->Hop(buffer_, local) : gcc_->Hop(buffer_, local);
    on_hop_(OdasFrame{next_hop_, d});
    ++next_hop_;
  }
  // Keep what the next frame reads (from the hop boundary at or before its first sample); the
  // rest goes once it is a few frames long, so that the erase stays cheap.
  const long long keep_from = std::max(0LL, ((next_hop_ + 1) * hop_ - frame_) / hop_ * hop_);
  if (keep_from - start_ >= 4LL * frame_) {
    for (std::vector<double>& b : buffer_) b.erase(b.begin(), b.begin() + (keep_from - start_));
    start_ = keep_from;
  }
}

}  // namespace diffloc
