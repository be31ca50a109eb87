#include "core/wedge_json.h"

#include <numbers>

namespace diffloc {
namespace {
nlohmann::json ToJson(const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }
}  // namespace

nlohmann::json WedgesToJson(const std::vector<Wedge>& wedges, const WedgeOptions& options) {
  nlohmann::json list = nlohmann::json::array();
  for (const Wedge& w : wedges) {
    list.push_back({{"a", ToJson(w.a)},
                    {"b", ToJson(w.b)},
                    {"e_z", ToJson(w.e_z)},
                    {"n1", ToJson(w.n1)},
                    {"n2", ToJson(w.n2)},
                    {"t1", ToJson(w.t1)},
                    {"t2", ToJson(w.t2)},
                    {"length_m", w.Length()},
                    {"theta_w_deg", w.theta_w * 180.0 / std::numbers::pi},
                    {"n", w.n},
                    {"pieces", w.num_pieces}});
  }
  return {{"theta_W_deg", options.theta_W_deg}, {"count", wedges.size()}, {"wedges", list}};
}

}  // namespace diffloc
