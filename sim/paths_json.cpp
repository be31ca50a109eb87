#include "sim/paths_json.h"

namespace diffloc {
namespace {
nlohmann::json ToJson(const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }
}  // namespace

nlohmann::json PathsToJson(const std::vector<PropagationPath>& paths, const Vec3& source,
                           const Vec3& receiver) {
  nlohmann::json list = nlohmann::json::array();
  for (const PropagationPath& p : paths) {
    nlohmann::json points = nlohmann::json::array();
    for (const Vec3& q : p.points) points.push_back(ToJson(q));
    nlohmann::json db = nlohmann::json::array(), re = nlohmann::json::array(),
                   im = nlohmann::json::array();
    const BandArray gain_db = p.GainDb();
    for (int b = 0; b < kNumBands; ++b) {
      db.push_back(gain_db[b]);
      re.push_back(p.gain[b].real());
      im.push_back(p.gain[b].imag());
    }
    list.push_back({{"kind", p.kind},
                    {"order", p.order},
                    {"reflections", p.reflections},
                    {"diffractions", p.diffractions},
                    {"points", points},
                    {"length_m", p.length_m},
                    {"delay_s", p.delay_s},
                    {"arrival_dir", ToJson(p.arrival_dir)},
                    {"gain_db", db},
                    {"gain_re", re},
                    {"gain_im", im}});
  }
  return {{"bands_hz", kBandCentresHz},
          {"source", ToJson(source)},
          {"receiver", ToJson(receiver)},
          {"count", paths.size()},
          {"paths", list}};
}

}  // namespace diffloc
