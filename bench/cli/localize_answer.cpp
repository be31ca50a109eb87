#include "bench/cli/localize_answer.h"

#include <algorithm>

#include "core/statistics.h"

namespace diffloc {
namespace {

bool IsStatic(const Trajectory& poses) {
  if (poses.IsFixed()) return true;
  const Vec3 first = poses.poses().front().pose.position;
  for (const TimedPose& p : poses.poses())
    if ((p.pose.position - first).norm() > 0.1) return false;
  return true;
}

std::string Xyz(const Vec3& p) {
  return "(" + FormatNumber(p.x()) + ", " + FormatNumber(p.y()) + ", " + FormatNumber(p.z()) + ")";
}

// The cloud's largest axis (m) from which an answer comes with a caution: the diffloc preset's
// σ_axis before it became the cut-off error's c.
constexpr double kLongCloudM = 1.0;

}  // namespace

LocalizeAnswer SummarizeLocalization(const std::vector<WindowEstimate>& estimates,
                                     const std::vector<OdasHop>& hops, const Trajectory& poses,
                                     int N_d, std::size_t wedges, double sigma_axis_m) {
  LocalizeAnswer a;
  a.static_array = IsStatic(poses);
  a.windows = static_cast<int>(estimates.size());
  std::vector<const WindowEstimate*> found;
  std::vector<double> axes;
  for (const WindowEstimate& e : estimates) {
    a.heard += e.has_observations;
    if (e.has_observations) axes.push_back(e.axis_m);
    // A held row (hold_s) repeats the estimate of an earlier window: counted apart, and kept
    // out of the median, which would otherwise weigh an estimate by the silence after it.
    if (e.converged && e.has_observations) found.push_back(&e);
    a.held += e.converged && !e.has_observations;
  }
  a.estimated = static_cast<int>(found.size());
  const bool any_delay = std::any_of(hops.begin(), hops.end(), [](const OdasHop& h) {
    return std::any_of(h.directions.begin(), h.directions.end(),
                       [](const ArrayDirection& d) { return d.delay_ms.has_value(); });
  });
  if (!found.empty()) {
    std::vector<double> found_axes;
    for (const WindowEstimate* e : found) found_axes.push_back(e->axis_m);
    a.axis_m = SpreadOf(found_axes).median;
    if (a.static_array) {
      for (int k = 0; k < 3; ++k) {
        std::vector<double> v;
        for (const WindowEstimate* e : found) v.push_back(e->position[k]);
        a.position[k] = SpreadOf(v).median;
      }
      std::vector<double> d;
      for (const WindowEstimate* e : found) d.push_back((e->position - a.position).norm());
      a.spread_m = SpreadOf(d).median;
    } else {
      a.position = found.back()->position;
      a.last_t = found.back()->t;
      for (std::size_t i = 1; i < found.size(); ++i)
        a.track_m += (found[i]->position - found[i - 1]->position).norm();
    }
    // A long cloud is reported with its uncertainty and a caution, not silence.
    if (a.axis_m >= kLongCloudM)
      a.hint = "the cloud is long (largest axis " + FormatNumber(a.axis_m) +
               " m): the windows fix a bearing better than a range; " +
               (any_delay ? "more windows (a longer recording) or a moving array narrow it"
                          : "the observations have no delay_ms, and `diffloc doa --onset` on "
                            "the recording adds each onset's arrivals");
    return a;
  }
  if (a.heard == 0) {
    a.hint =
        "no window has a direction above the reader's E threshold: check --observations (is it "
        "the SSL output, not SST?) and energy_threshold in --params";
  } else if (N_d > 0 && wedges == 0) {
    a.hint =
        "the mesh has no wedges, so nothing diffracts: see `diffloc mesh-info --mesh M` (a mesh "
        "in the wrong units, or too coarse a theta_W_deg)";
  } else if (!any_delay) {
    a.hint =
        "the observations are ordinary hops (no delay_ms): out of line of sight one direction "
        "per window gives no range. Run `diffloc doa --onset` on the recording to add each "
        "onset's arrivals, or --preset paper to report bearings as positions";
  } else if (sigma_axis_m > 0) {
    a.hint = "the particle cloud never converged: its largest axis was " +
             FormatNumber(SpreadOf(axes).median) + " m (median over windows with sound), above " +
             "sigma_axis = " + FormatNumber(sigma_axis_m) +
             " m; more windows (a longer recording) or a larger sigma_axis in --params";
  } else {
    a.hint = "the particle cloud never converged (convergence: det)";
  }
  return a;
}

std::string AnswerText(const LocalizeAnswer& a) {
  if (a.estimated == 0) return "no estimate: " + a.hint + "\n";
  const std::string share =
      FormatNumber(a.heard ? 100.0 * a.estimated / a.heard : 0.0, "%.0f") + " % of the " +
      std::to_string(a.heard) + " windows with sound" +
      (a.held ? "; " + std::to_string(a.held) + " more held through windows without one" : "");
  if (a.static_array)
    return "source at " + Xyz(a.position) + " m: the median of " + std::to_string(a.estimated) +
           " estimates (" + share + "), spread " + FormatNumber(a.spread_m) +
           " m (median distance from it), uncertainty " + FormatNumber(a.axis_m) +
           " m (the cloud's largest axis)\n" + (a.hint.empty() ? "" : "note: " + a.hint + "\n");
  return "source last at " + Xyz(a.position) + " m (t = " + FormatNumber(a.last_t, "%.1f") +
         " s); " + std::to_string(a.estimated) + " estimates (" + share + ") along a track of " +
         FormatNumber(a.track_m, "%.1f") + " m, uncertainty " + FormatNumber(a.axis_m) +
         " m (the cloud's largest axis)\n" + (a.hint.empty() ? "" : "note: " + a.hint + "\n");
}

nlohmann::ordered_json AnswerJson(const LocalizeAnswer& a) {
  nlohmann::ordered_json j;
  j["windows"] = a.windows;
  j["with_sound"] = a.heard;
  j["estimated"] = a.estimated;
  j["held"] = a.held;
  j["static_array"] = a.static_array;
  if (a.estimated == 0) {
    j["position"] = nullptr;
    j["hint"] = a.hint;
    return j;
  }
  j["position"] = {a.position.x(), a.position.y(), a.position.z()};
  j["axis_m"] = a.axis_m;
  if (!a.hint.empty()) j["hint"] = a.hint;
  if (a.static_array) {
    j["spread_m"] = a.spread_m;
  } else {
    j["t"] = a.last_t;
    j["track_m"] = a.track_m;
  }
  return j;
}

}  // namespace diffloc
