#include "sim/odas_writer.h"

#include <cmath>
#include <nlohmann/json.hpp>

namespace diffloc {

std::vector<OdasFrame> InterleaveOnsetFrames(const std::vector<OdasFrame>& hops,
                                             const std::vector<OdasFrame>& onset_frames) {
  std::vector<OdasFrame> all;
  all.reserve(hops.size() + onset_frames.size());
  std::size_t o = 0;
  for (const OdasFrame& hop : hops) {
    all.push_back(hop);
    for (; o < onset_frames.size() && onset_frames[o].time_stamp <= hop.time_stamp; ++o)
      all.push_back(onset_frames[o]);
  }
  all.insert(all.end(), onset_frames.begin() + static_cast<long>(o), onset_frames.end());
  return all;
}

std::string WriteOdasSsl(const std::vector<OdasFrame>& frames, int slots) {
  std::string out;
  for (const OdasFrame& frame : frames) {
    nlohmann::ordered_json src = nlohmann::ordered_json::array();
    const int count = frame.onset ? static_cast<int>(frame.sources.size()) : slots;
    for (int i = 0; i < count; ++i) {
      nlohmann::ordered_json s;
      if (i < static_cast<int>(frame.sources.size())) {
        const ObservedDirection& d = frame.sources[i];
        s["x"] = d.direction.x();
        s["y"] = d.direction.y();
        s["z"] = d.direction.z();
        s["E"] = d.energy;
        if (d.delay_ms) s["delay_ms"] = std::round(*d.delay_ms * 1000.0) / 1000.0;
        if (d.spread_deg) s["spread_deg"] = std::round(*d.spread_deg * 100.0) / 100.0;
      } else {
        s["x"] = 0.0;
        s["y"] = 0.0;
        s["z"] = 0.0;
        s["E"] = 0.0;
      }
      src.push_back(s);
    }
    nlohmann::ordered_json object;
    object["timeStamp"] = frame.time_stamp;
    object["src"] = src;
    out += object.dump() + "\n";
  }
  return out;
}

}  // namespace diffloc
