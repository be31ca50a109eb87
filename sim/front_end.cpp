#include "sim/front_end.h"

#include <stdexcept>

#include "core/error.h"
#include "sim/gcc_phat.h"

namespace diffloc {

std::vector<OdasFrame> Observations::Frames() const {
  return InterleaveOnsetFrames(hops, onset_frames);
}

std::vector<ObservedDirection> FrontEnd::HearPaths(const std::vector<SourcePaths>&,
                                                   const Eigen::Quaterniond&,
                                                   std::mt19937_64&) const {
  throw std::logic_error("FrontEnd::HearPaths on a front end that hears audio");
}

Observations FrontEnd::HearAudio(const Channels&, long long) const {
  throw std::logic_error("FrontEnd::HearAudio on a front end that hears paths");
}

namespace {

// geometric (DESIGN §6.4): directions drawn from the paths with a DoA error model.
class GeometricKind : public FrontEnd {
 public:
  explicit GeometricKind(const FrontEndContext& c)
      : model_(c.geometric, c.sources, c.speed_of_sound, c.common) {}
  FrontEndInput input() const override { return FrontEndInput::kPaths; }
  std::vector<ObservedDirection> HearPaths(const std::vector<SourcePaths>& sources,
                                           const Eigen::Quaterniond& world_to_array,
                                           std::mt19937_64& rng) const override {
    return model_.Hop(sources, world_to_array, rng);
  }

 private:
  GeometricFrontEnd model_;
};

// SRP-PHAT's peaks of every hop, as ODAS reports them.
Observations SrpPhatHops(const FrontEndContext& c, const Channels& audio, long long hop_count) {
  Observations out;
  SrpPhat srp(c.array, c.sample_rate_hz, c.srp);
  out.hops.reserve(static_cast<std::size_t>(std::max(0LL, hop_count)));
  for (long long h = 0; h < hop_count; ++h) out.hops.push_back({h, srp.Hop(audio, h)});
  return out;
}

// srp-phat (DESIGN §6.4).
class SrpPhatKind : public FrontEnd {
 public:
  explicit SrpPhatKind(const FrontEndContext& c) : context_(c) {
    SrpPhat check(c.array, c.sample_rate_hz, c.srp);  // invalid settings fail here, not later
  }
  FrontEndInput input() const override { return FrontEndInput::kAudio; }
  Observations HearAudio(const Channels& audio, long long hop_count) const override {
    return SrpPhatHops(context_, audio, hop_count);
  }

 private:
  FrontEndContext context_;
};

// onset (DESIGN §6.5): SRP-PHAT's hops, and each onset's first arrivals with their delays.
class OnsetKind : public FrontEnd {
 public:
  explicit OnsetKind(const FrontEndContext& c) : context_(c) {
    OnsetFrontEnd check(c.array, c.sample_rate_hz, c.onset, c.srp);
  }
  FrontEndInput input() const override { return FrontEndInput::kAudio; }
  Observations HearAudio(const Channels& audio, long long hop_count) const override {
    Observations out = SrpPhatHops(context_, audio, hop_count);
    OnsetFrontEnd onsets(context_.array, context_.sample_rate_hz, context_.onset, context_.srp);
    out.onsets = onsets.Process(audio);
    out.onset_frames = OnsetFrontEnd::ToFrames(out.onsets, context_.srp.hop);
    return out;
  }

 private:
  FrontEndContext context_;
};

// gcc-phat (sim/gcc_phat.h): one direction per hop from the pairs' GCC-PHAT delays.
class GccPhatKind : public FrontEnd {
 public:
  explicit GccPhatKind(const FrontEndContext& c) : context_(c) {
    GccPhat check(c.array, c.sample_rate_hz, c.srp);
  }
  FrontEndInput input() const override { return FrontEndInput::kAudio; }
  Observations HearAudio(const Channels& audio, long long hop_count) const override {
    Observations out;
    GccPhat gcc(context_.array, context_.sample_rate_hz, context_.srp);
    for (long long h = 0; h < hop_count; ++h) out.hops.push_back({h, gcc.Hop(audio, h)});
    return out;
  }

 private:
  FrontEndContext context_;
};

template <typename Kind>
std::unique_ptr<FrontEnd> Make(const FrontEndContext& context) {
  return std::make_unique<Kind>(context);
}

}  // namespace

const std::vector<FrontEndType>& FrontEndTypes() {
  static const std::vector<FrontEndType> types = {
      {"geometric", FrontEndInput::kPaths,
       "directions drawn from the propagation paths with a DoA error model (fast, for sweeps)",
       Make<GeometricKind>, ""},
      {"srp-phat", FrontEndInput::kAudio,
       "SRP-PHAT's strongest peaks per hop on the array's audio, as ODAS reports them",
       Make<SrpPhatKind>, "-srp"},
      {"onset", FrontEndInput::kAudio,
       "srp-phat's hops plus each sound onset's first arrivals with their delays", Make<OnsetKind>,
       "-onset"},
      {"gcc-phat", FrontEndInput::kAudio,
       "one direction per hop fitted to the microphone pairs' GCC-PHAT delays (the textbook "
       "baseline)",
       Make<GccPhatKind>, "-gcc"},
  };
  return types;
}

const FrontEndType* FindFrontEndType(const std::string& name) {
  for (const FrontEndType& t : FrontEndTypes())
    if (name == t.name) return &t;
  return nullptr;
}

std::string FrontEndNames(FrontEndInput input) {
  std::string names;
  for (const FrontEndType& t : FrontEndTypes())
    if (t.input == input) names += (names.empty() ? "" : ", ") + std::string(t.name);
  return names;
}

std::string FrontEndNames() {
  std::string names;
  for (const FrontEndType& t : FrontEndTypes())
    names += (names.empty() ? "" : ", ") + std::string(t.name);
  return names;
}

std::unique_ptr<FrontEnd> MakeFrontEnd(const std::string& name, const FrontEndContext& context) {
  const FrontEndType* type = FindFrontEndType(name);
  if (!type)
    throw InputError("front end '" + name + "' is unknown (choose " + FrontEndNames() + ")");
  return type->make(context);
}

}  // namespace diffloc
