#include "sim/onset_front_end.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <numbers>
#include <optional>

#include "core/error.h"
#include "core/option_check.h"
#include "sim/short_time_energy.h"

namespace diffloc {

bool OnsetOptions::IsValid(std::string* error) const {
  // Named as in a scenario's frontend.onset.
  const OptionCheck c(error);
  return c.InRange("energy_window_ms", energy_window_ms, 0, 100, true) &&
         c.InRange("energy_step_ms", energy_step_ms, 0, energy_window_ms, true) &&
         c.InRange("rise_db", rise_db, 0, 60, true) &&
         c.InRange("history_ms", history_ms, 0, 2000, true) &&
         c.InRange("floor_margin_db", floor_margin_db, 0, 80) &&
         c.InRange("min_gap_ms", min_gap_ms, 0, 60000) &&
         c.InRange("backtrack_db", backtrack_db, 0, rise_db) &&
         c.InRange("backtrack_ms", backtrack_ms, 0, 100) &&
         c.PowerOfTwo("frame", frame, 16, 4096) && c.InRange("step", step, 1, frame) &&
         c.InRange("before_ms", before_ms, 0, 100) &&
         c.InRange("after_ms", after_ms, 0, 1000, true) &&
         c.InRange("tukey_alpha", tukey_alpha, 0, 1, true) &&
         c.Band(min_frequency_hz, max_frequency_hz) &&
         c.That(!octave_bands || min_frequency_hz > 0, "min_frequency_hz", min_frequency_hz,
                "must be positive with octave_bands (the octaves start there)") &&
         c.InRange("phat_beta", phat_beta, 0, 1) && c.InRange("grid_level", grid_level, 0, 6) &&
         c.InRange("threshold_factor", threshold_factor, 1, 100) &&
         c.InRange("noise_frames", noise_frames, 1, 1000) &&
         c.InRange("rise_fraction", rise_fraction, 0, 1) &&
         c.InRange("edge_smooth_ms", edge_smooth_ms, 0, 10, true) &&
         c.InRange("persist_frames", persist_frames, 1, 16) &&
         c.InRange("max_arrivals", max_arrivals, 1, 64) &&
         c.InRange("theta_merge_deg", theta_merge_deg, 0, 90, false, true);
}

namespace {

// The range a later arrival's beam lag is searched in, around its leading edge's delay, and the
// least delay an arrival may have after the first.
constexpr double kLagBeforeMs = 4.0, kLagAfterMs = 1.0, kMinLagMs = 0.25;
// The octaves stop at this fraction of the Nyquist frequency, whatever max_frequency_hz says:
// a band-pass centred near or above it is not one.
constexpr double kOctaveTopOfNyquist = 0.9;

SrpPhatOptions ShortFrameOptions(const OnsetOptions& o, SrpPhatOptions base) {
  base.frame = o.frame;
  base.hop = o.step;
  base.tukey_alpha = o.tukey_alpha;
  base.min_frequency_hz = o.min_frequency_hz;
  base.max_frequency_hz = o.max_frequency_hz;
  base.phat_beta = o.phat_beta;
  if (o.grid_level > 0) base.grid_level = o.grid_level;
  return base;
}

const OnsetOptions& Checked(const OnsetOptions& o, const MicArray& array, double fs,
                            const SrpPhatOptions& base) {
  std::string why;
  if (!o.IsValid(&why)) throw InputError("frontend.onset: " + why);
  const double delay_samples = array.Aperture() / base.speed_of_sound * fs;
  if (o.frame < 2 * delay_samples)
    throw InputError("frontend.onset.frame = " + std::to_string(o.frame) +
                     ": must be at least twice the array's largest delay (" +
                     std::to_string(delay_samples) + " samples)");
  if (o.octave_bands && o.min_frequency_hz >= kOctaveTopOfNyquist * 0.5 * fs)
    throw InputError("frontend.onset.min_frequency_hz = " + std::to_string(o.min_frequency_hz) +
                     ": must be below " + std::to_string(kOctaveTopOfNyquist * 0.5 * fs) +
                     " Hz with octave_bands (the octaves stop there at " + std::to_string(fs) +
                     " Hz sampling)");
  return o;
}

double Percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
  return v[k];
}

}  // namespace

OnsetFrontEnd::OnsetFrontEnd(const MicArray& array, double sample_rate_hz,
                             const OnsetOptions& options, const SrpPhatOptions& base)
    : options_(Checked(options, array, sample_rate_hz, base)),
      fs_(sample_rate_hz),
      srp_(array, sample_rate_hz, ShortFrameOptions(options, base)),
      timer_(array, sample_rate_hz, options.min_frequency_hz, options.max_frequency_hz,
             base.speed_of_sound, options.edge_smooth_ms) {}

std::vector<Onset> OnsetFrontEnd::DetectOnsets(const Channels& channels) const {
  const long long window = std::max(1L, std::lround(options_.energy_window_ms * 1e-3 * fs_));
  const long long step = std::max(1L, std::lround(options_.energy_step_ms * 1e-3 * fs_));
  std::vector<Onset> onsets = DetectIn(ShortTimeEnergy(channels, window, step));
  if (!options_.octave_bands) return onsets;
  // Each octave's onsets join the whole band's where none lies within min_gap_ms: a syllable that
  // rises in one octave while the others still hold the last one's tail. The whole band's keep
  // their times (a clap rises in every octave at once).
  std::vector<Onset> extra;
  const double top = std::min(options_.max_frequency_hz, kOctaveTopOfNyquist * 0.5 * fs_);
  for (const auto& [lo, hi] : OctaveBands(options_.min_frequency_hz, top)) {
    // The band's filters delay its envelope by their group delay at the centre: moved back.
    const long long delay = std::lround(BandPassGroupDelayS(lo, hi) * fs_);
    // Every other microphone: a rise in an octave shows at each of them, at half the cost.
    for (Onset o : DetectIn(BandShortTimeEnergy(channels, 2, fs_, lo, hi, window, step))) {
      o.sample = std::max(0LL, o.sample - delay);
      o.detected = std::max(0LL, o.detected - delay);
      extra.push_back(o);
    }
  }
  std::stable_sort(extra.begin(), extra.end(),
                   [](const Onset& a, const Onset& b) { return a.detected < b.detected; });
  const double gap = options_.min_gap_ms * 1e-3 * fs_;
  for (const Onset& o : extra) {
    const bool near = std::any_of(onsets.begin(), onsets.end(), [&](const Onset& k) {
      return std::abs(static_cast<double>(o.detected - k.detected)) < gap;
    });
    if (!near) onsets.push_back(o);
  }
  std::stable_sort(onsets.begin(), onsets.end(),
                   [](const Onset& a, const Onset& b) { return a.detected < b.detected; });
  return onsets;
}

std::vector<Onset> OnsetFrontEnd::DetectIn(const std::vector<double>& energy) const {
  std::vector<Onset> onsets;
  if (energy.empty()) return onsets;
  const long long window = std::max(1L, std::lround(options_.energy_window_ms * 1e-3 * fs_));
  const long long step = std::max(1L, std::lround(options_.energy_step_ms * 1e-3 * fs_));
  const double step_ms = 1e3 * step / fs_;
  const int history = std::max(1, static_cast<int>(std::lround(options_.history_ms / step_ms)));
  const int back = static_cast<int>(std::lround(options_.backtrack_ms / step_ms));
  const double floor = Percentile(energy, 0.1) * std::pow(10.0, options_.floor_margin_db / 10);
  const double rise = std::pow(10.0, options_.rise_db / 10);
  const double backtrack = std::pow(10.0, options_.backtrack_db / 10);
  long long last = -1;
  std::vector<double> past;
  // The history's minimum, slid along (indices of increasing energy, the oldest first): a window
  // below rise × that minimum is below rise × the history's median too, which then need not be
  // found — the case of almost every step.
  std::deque<std::size_t> minima;
  const std::size_t H = static_cast<std::size_t>(history);
  for (std::size_t k = 0; k < energy.size(); ++k) {
    if (k > 0) {  // window k − 1 joins the history [k − H, k), window k − H − 1 leaves it
      while (!minima.empty() && energy[minima.back()] >= energy[k - 1]) minima.pop_back();
      minima.push_back(k - 1);
      while (minima.front() + H < k) minima.pop_front();
    }
    if (k < H) continue;
    const double least = energy[minima.front()];  // the minimum over [k − H, k)
    const long long sample = window + static_cast<long long>(k) * step;  // window's end
    if (last >= 0 && 1e3 * (sample - last) / fs_ < options_.min_gap_ms) continue;
    if (energy[k] < floor) continue;
    if (energy[k] < rise * least) continue;
    past.assign(energy.begin() + static_cast<long>(k) - history,
                energy.begin() + static_cast<long>(k));
    const double background = Percentile(past, 0.5);
    if (energy[k] < rise * background) continue;
    // Back to where the rise began: the earliest window, within backtrack_ms and after the
    // previous onset, from which on the energy stays above backtrack × background.
    std::size_t first = k;
    for (std::size_t j = k; j-- > 0 && static_cast<int>(k - j) <= back;) {
      const long long s = window + static_cast<long long>(j) * step;
      if (energy[j] < backtrack * background || (last >= 0 && s <= last)) break;
      first = j;
    }
    Onset onset;
    // The window that first rose ends at its sample; the sound began within it.
    onset.sample = window + static_cast<long long>(first) * step - window;
    onset.detected = sample;
    onsets.push_back(onset);
    last = sample;
  }
  return onsets;
}

std::vector<Onset> OnsetFrontEnd::Process(const Channels& channels) {
  std::vector<Onset> onsets = DetectOnsets(channels);
  const int N = options_.frame;
  const double cos_merge = std::cos(options_.theta_merge_deg * std::numbers::pi / 180.0);
  const long long before = std::lround(options_.before_ms * 1e-3 * fs_);
  const long long after = std::lround(options_.after_ms * 1e-3 * fs_);
  const long long quiet_end_gap = std::lround(2e-3 * fs_);
  const long long history = std::lround(options_.history_ms * 1e-3 * fs_);
  for (Onset& onset : onsets) {
    // The frames' noise floor: short frames spread over the quiet history before the onset.
    std::vector<double> quiet;
    const long long q_end = onset.sample - before - quiet_end_gap;
    const long long q_begin = std::max<long long>(N, q_end - history);
    for (int f = 0; f < options_.noise_frames && q_end > q_begin; ++f) {
      const long long end = q_begin + (q_end - q_begin) * (f + 1) / options_.noise_frames;
      // Only the strongest peak counts: the search stops after it.
      const std::vector<ObservedDirection> peaks =
          srp_.FrameEndingAt(channels, end, std::numeric_limits<double>::infinity());
      if (!peaks.empty()) quiet.push_back(peaks.front().energy);
    }
    onset.noise_floor = Percentile(quiet, 0.9);
    onset.threshold = options_.threshold_factor * onset.noise_floor;
    const long long first_start = onset.sample - before;
    std::vector<long long> found_at;    // each arrival's time: its backtracked frame's start
    std::vector<long long> first_peak;  // the start of the frame where it first peaked
    // Each frame's peaks by its start, as they are needed: strongest first, down to the first
    // below the threshold (the weaker ones are not sought, and not looked at).
    std::map<long long, std::vector<ObservedDirection>> frames;
    const auto peaks_from = [&](long long start) -> const std::vector<ObservedDirection>& {
      auto [it, added] = frames.try_emplace(start);
      if (added) it->second = srp_.FrameEndingAt(channels, start + N, onset.threshold);
      return it->second;
    };
    const auto persists = [&](const ObservedDirection& peak, long long start) {
      for (int k = 1; k < options_.persist_frames; ++k) {
        bool again = false;
        for (const ObservedDirection& p : peaks_from(start + k * options_.step)) {
          if (p.energy < onset.threshold) break;
          again |= p.direction.dot(peak.direction) >= cos_merge;
        }
        if (!again) return false;
      }
      return true;
    };
    for (long long start = first_start; start <= onset.sample + after; start += options_.step) {
      if (static_cast<int>(onset.arrivals.size()) >= options_.max_arrivals) break;
      const std::vector<ObservedDirection> peaks = peaks_from(start);
      frames.erase(frames.begin(), frames.upper_bound(start));  // the frames behind are done
      for (const ObservedDirection& peak : peaks) {
        if (peak.energy < onset.threshold) break;  // peaks come strongest first
        bool known = false;
        for (const ObservedDirection& a : onset.arrivals)
          known |= a.direction.dot(peak.direction) >= cos_merge;
        if (known || !persists(peak, start)) continue;
        // A later, weaker sound becomes a peak only once it stands out of what came before it;
        // its arrival is the earliest frame, going back, from which the response towards it
        // stays above rise_fraction of the peak's E and above the threshold.
        // Back in whole steps, then within the last step in eighths of it.
        const double needed = std::max(onset.threshold, options_.rise_fraction * peak.energy);
        auto holds = [&](long long s) {
          return s >= first_start &&
                 srp_.ResponsesAt(channels, s + N, {peak.direction}).front() >= needed;
        };
        long long at = start;
        while (holds(at - options_.step)) at -= options_.step;
        const long long fine = std::max(1, options_.step / 8);
        const long long coarse = at;
        while (at - fine > coarse - options_.step && holds(at - fine)) at -= fine;
        onset.arrivals.push_back(peak);
        found_at.push_back(at);
        first_peak.push_back(start);
        if (static_cast<int>(onset.arrivals.size()) >= options_.max_arrivals) break;
      }
    }
    std::vector<double> arrival_time(found_at.begin(), found_at.end());  // samples
    if (options_.beam_timing && !onset.arrivals.empty()) {
      // Search from half a frame before each arrival's backtracked frame to the end of the frame
      // where it first peaked; the segment covers every range.
      const long long seg_begin = first_start - N;
      const long long seg_end = onset.sample + after + 2 * N;
      timer_.Load(channels, seg_begin, seg_end);
      for (std::size_t i = 0; i < onset.arrivals.size(); ++i) {
        const std::optional<long long> edge =
            timer_.LeadingEdge(onset.arrivals[i].direction, found_at[i] - N / 2, first_peak[i] + N);
        if (edge) found_at[i] = *edge;
      }
      // Each later arrival's delay after the first from the lag between their beams, searched
      // from kLagBefore before to kLagAfter after its edge's delay (edges of slowly rising sounds
      // come late; a voice's beams repeat every pitch period, so the range stays inside one).
      const std::size_t first = static_cast<std::size_t>(
          std::min_element(found_at.begin(), found_at.end()) - found_at.begin());
      const long long lag_before = std::lround(kLagBeforeMs * 1e-3 * fs_);
      const long long lag_after = std::lround(kLagAfterMs * 1e-3 * fs_);
      const long long min_lag = std::lround(kMinLagMs * 1e-3 * fs_);
      std::vector<double> refined(found_at.begin(), found_at.end());
      for (std::size_t i = 0; i < onset.arrivals.size() && options_.beam_lag; ++i) {
        if (i == first) continue;
        const long long coarse = found_at[i] - found_at[first];
        const std::optional<double> lag =
            timer_.BeamLag(onset.arrivals[first].direction, onset.arrivals[i].direction,
                           std::max(min_lag, coarse - lag_before), coarse + lag_after);
        if (lag) refined[i] = found_at[first] + *lag;
      }
      arrival_time = refined;
    }
    // In order of arrival, each delay after the first.
    std::vector<std::size_t> order(onset.arrivals.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return arrival_time[a] < arrival_time[b];
    });
    std::vector<ObservedDirection> sorted;
    for (std::size_t i : order) {
      sorted.push_back(onset.arrivals[i]);
      sorted.back().delay_ms = 1e3 * (arrival_time[i] - arrival_time[order.front()]) / fs_;
    }
    onset.arrivals = std::move(sorted);
  }
  return onsets;
}

std::vector<OdasFrame> OnsetFrontEnd::ToFrames(const std::vector<Onset>& onsets, int hop) {
  std::vector<OdasFrame> frames;
  for (const Onset& onset : onsets) {
    if (onset.arrivals.empty()) continue;
    OdasFrame frame;
    frame.time_stamp = onset.sample / hop;
    frame.sources = onset.arrivals;
    frame.onset = true;
    frames.push_back(std::move(frame));
  }
  return frames;
}

}  // namespace diffloc
