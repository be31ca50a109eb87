// diffloc: an audio front end that hears hop by hop (srp-phat, gcc-phat) fed its recording as a
// stream — samples in blocks of any size, as a robot's microphones deliver them (`diffloc doa
// --stream`). Each hop's directions come as soon as the last sample of its frame arrives, and are
// HearAudio's for the whole recording (the same frame is read); memory holds one frame.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "sim/front_end.h"
#include "sim/gcc_phat.h"
#include "sim/srp_phat.h"

namespace diffloc {

class HopStream {
 public:
  using HopSink = std::function<void(const OdasFrame&)>;
  // `kind`: srp-phat or gcc-phat (the onset kind needs the whole recording's noise floor).
  // Throws InputError for another kind or invalid settings.
  HopStream(const std::string& kind, const FrontEndContext& context, HopSink on_hop);
  ~HopStream();

  // `frames` samples of every channel, interleaved (frame-major, the array's channel order).
  void Feed(const double* interleaved, std::size_t frames);
  long long hops() const { return next_hop_; }
  int channels() const { return static_cast<int>(buffer_.size()); }

 private:
  std::unique_ptr<SrpPhat> srp_;
  std::unique_ptr<GccPhat> gcc_;
  HopSink on_hop_;
  int hop_ = 0, frame_ = 0;
  Channels buffer_;      // samples start_ … start_ + size − 1 of every channel
  long long start_ = 0;  // a multiple of the hop
  long long next_hop_ = 0;
};

}  // namespace diffloc
