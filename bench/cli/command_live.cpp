// `diffloc live --mesh M (--pose … | --poses P | --pose-stream SRC) --odas SRC`: the localizer on a
// stream of ODAS SSL JSON — standard input (`-`), a file followed as it grows, or
// `tcp://HOST:PORT`, where diffloc listens and odaslive connects as its SSL sink (`odas-config
// --ssl-socket HOST:PORT`). The poses may stream too: `--pose-stream SRC` reads TUM lines from a
// second source of the same kinds. One JSON line per window, flushed as soon as the window closes:
//   {"t":…,"x":…,"y":…,"z":…,"converged":…,"axis_m":…,"ess":…}   (x, y, z null without an estimate)
// Faults are expected (docs/decisions/2026-12-18-streams.md): a malformed, truncated or
// out-of-order object or pose line is skipped with a warning naming its byte offset; a connection
// that drops is waited for again; with streamed poses a hop waits until a pose at or after its time
// has arrived, and a hop inside a gap of more than --max-pose-gap-s between two poses, or outside
// the poses, is skipped with a warning (its window gets no directions from it).
// SIGINT and SIGTERM end the streams: the open window is stepped and written, and live exits 0.
// At the end, a summary goes to standard error, with the latency from the arrival of the hop that
// closed each window to its line being written (median and maximum).

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <thread>

#include "bench/cli/byte_stream.h"
#include "bench/cli/command.h"
#include "bench/cli/localizer_inputs.h"
#include "core/error.h"
#include "core/odas_stream.h"
#include "core/statistics.h"
#include "core/tum_stream.h"

namespace diffloc {
namespace {

using Clock = std::chrono::steady_clock;

struct LiveArgs {
  LocalizerInputArgs inputs;
  std::string odas, pose_stream;
  double idle_s = 0;
  double max_pose_gap_s = 0.5;
};

// What both streams feed, under one lock: hops wait in `pending_` until the poses reach their time
// (or the pose stream ends); with streamed poses the mesh is loaded, and the localizer built, at
// the first pose (its position orients the mesh's normals, as a --poses file's first pose does).
class LiveSession {
 public:
  LiveSession(const LiveArgs& args, CommandIo io) : args_(args), io_(io) {
    if (!streamed()) {
      LocalizerInputs in = LoadLocalizerInputs(args.inputs, io.err);
      options_ = in.options;
      odas_ = in.odas;
      poses_ = std::move(in.poses);
      Start(in.mesh);
      return;
    }
    if (!args.inputs.poses.empty() || !args.inputs.pose.empty())
      throw InputError("give exactly one of --poses, --pose and --pose-stream");
    if (args.pose_stream == "-" && args.odas == "-")
      throw InputError("--odas and --pose-stream cannot both be standard input");
    if (!(args.max_pose_gap_s > 0)) throw InputError("--max-pose-gap-s: must be > 0");
    LoadLocalizerSettings(args.inputs, &options_, &odas_);
  }

  const OdasReadOptions& odas() const { return odas_; }
  bool streamed() const { return !args_.pose_stream.empty(); }

  void AddHop(const OdasHop& hop) {
    const std::lock_guard<std::mutex> lock(mutex_);
    pending_.push_back({hop, Clock::now()});
    Release();
  }

  void AddPose(const TimedPose& pose) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!poses_) {
      poses_.emplace(std::vector<TimedPose>{pose});
      Start(LoadLocalizerMesh(args_.inputs, pose.pose.position, io_.err));
    } else {
      poses_->Append(pose);  // the parser has already refused times that do not increase
    }
    Release();
  }

  // No pose will come any more: every waiting hop is decided with the poses there are.
  void EndPoses() {
    const std::lock_guard<std::mutex> lock(mutex_);
    poses_ended_ = true;
    Release();
  }

  // Steps the open window and writes the summary.
  void Finish(const OdasStreamParser& odas, const TumStreamParser* poses) {
    const std::lock_guard<std::mutex> lock(mutex_);
    poses_ended_ = true;
    Release();
    finishing_ = true;
    if (stream_) stream_->Finish();
    io_.err << "diffloc live: " << odas.bytes() << " bytes, " << odas.objects_used()
            << " objects used, " << odas.objects_skipped() << " skipped, " << hops_outside_
            << " outside the poses";
    if (poses)
      io_.err << "; " << poses->poses_used() << " poses, " << poses->lines_skipped()
              << " pose lines skipped, " << hops_in_gaps_ << " hops in pose gaps";
    io_.err << "; " << windows_ << " windows, " << estimates_ << " estimates\n";
    for (const auto& [latencies, which] :
         {std::pair{&latencies_ms_[0], "windows"},
          std::pair{&latencies_ms_[1], "windows with directions"}}) {
      const Spread latency = SpreadOf(*latencies);
      if (latency.n == 0) continue;
      io_.err << "diffloc live: latency from a window's closing hop to its estimate: median "
              << FormatNumber(latency.median, "%.3f") << " ms, max "
              << FormatNumber(*std::max_element(latencies->begin(), latencies->end()), "%.3f")
              << " ms over " << latency.n << " " << which << "\n";
    }
  }

  void Warn(const std::string& what) {
    const std::lock_guard<std::mutex> lock(mutex_);
    io_.err << "diffloc live: " << what << std::endl;
  }

 private:
  struct Pending {
    OdasHop hop;
    Clock::time_point arrived;
  };

  void Start(const Mesh& mesh) {
    localizer_ = std::make_unique<Localizer>(mesh, options_);
    stream_ = std::make_unique<LocalizerStream>(localizer_.get(), &*poses_,
                                                [this](const WindowEstimate& e) { Write(e); });
  }

  // Passes on every waiting hop whose pose is known (all of them once the poses have ended).
  void Release() {
    while (!pending_.empty()) {
      const Pending& p = pending_.front();
      const double t = p.hop.time_s;
      if (streamed() && !poses_ended_ && (!poses_ || poses_->poses().back().t < t)) return;
      if (const std::optional<std::string> why = Unposed(t)) {
        if (!why->empty())
          WarnLocked(args_.odas + ": timeStamp " + std::to_string(p.hop.time_stamp) + ": " + *why);
        pending_.pop_front();
        continue;
      }
      closing_hop_arrived_ = p.arrived;
      try {
        stream_->Add(p.hop);
      } catch (const InputError& e) {
        ++hops_outside_;
        WarnLocked(args_.odas + ": timeStamp " + std::to_string(p.hop.time_stamp) + ": " +
                   e.what() + "; skipped");
      }
      pending_.pop_front();
    }
  }

  // Why a hop at t has no streamed pose to be rotated with (empty when that was already said: one
  // warning per gap), or nothing (a --poses file's or a fixed pose is checked by the stream
  // itself).
  std::optional<std::string> Unposed(double t) {
    if (!streamed()) return std::nullopt;
    if (!poses_) {
      ++hops_outside_;
      return "no pose arrived; skipped";
    }
    const std::vector<TimedPose>& p = poses_->poses();
    const auto after = std::upper_bound(p.begin(), p.end(), t,
                                        [](double x, const TimedPose& q) { return x < q.t; });
    if (t < p.front().t - 0.05 || (after == p.end() && t > p.back().t + 0.05)) {
      ++hops_outside_;
      return "outside the poses (" + std::to_string(p.front().t) + " .. " +
             std::to_string(p.back().t) + " s); skipped";
    }
    if (after != p.begin() && after != p.end() &&
        after->t - (after - 1)->t > args_.max_pose_gap_s) {
      ++hops_in_gaps_;
      const double gap_begin = (after - 1)->t;
      if (gap_begin == warned_gap_) return std::string();
      warned_gap_ = gap_begin;
      std::ostringstream msg;
      msg << "in a gap of " << after->t - gap_begin << " s between the poses at " << gap_begin
          << " and " << after->t << " s (more than --max-pose-gap-s " << args_.max_pose_gap_s
          << "); its hops are skipped";
      return msg.str();
    }
    return std::nullopt;
  }

  void Write(const WindowEstimate& e) {
    nlohmann::ordered_json line;
    line["t"] = std::round(e.t * 1e6) / 1e6;  // the window centre, without binary noise
    for (int i = 0; i < 3; ++i)
      line[std::string(1, "xyz"[i])] =
          e.converged ? nlohmann::ordered_json(e.position[i]) : nlohmann::ordered_json(nullptr);
    line["converged"] = e.converged;
    line["axis_m"] = e.axis_m;
    line["ess"] = e.ess;
    io_.out << line.dump() << std::endl;  // flushed: the robot reads it now
    ++windows_;
    estimates_ += e.converged;
    if (!finishing_) {  // closed by a hop, not by the end of the stream
      const double ms =
          std::chrono::duration<double, std::milli>(Clock::now() - closing_hop_arrived_).count();
      latencies_ms_[0].push_back(ms);
      if (e.has_observations) latencies_ms_[1].push_back(ms);
    }
  }

  void WarnLocked(const std::string& what) { io_.err << "diffloc live: " << what << std::endl; }

  const LiveArgs& args_;
  CommandIo io_;
  std::mutex mutex_;
  LocalizerOptions options_;
  OdasReadOptions odas_;
  std::optional<Trajectory> poses_;
  std::unique_ptr<Localizer> localizer_;
  std::unique_ptr<LocalizerStream> stream_;
  std::deque<Pending> pending_;
  bool poses_ended_ = false, finishing_ = false;
  Clock::time_point closing_hop_arrived_;
  long long windows_ = 0, estimates_ = 0, hops_outside_ = 0, hops_in_gaps_ = 0;
  std::vector<double> latencies_ms_[2];  // every window closed by a hop; those with directions
  double warned_gap_ = -1e300;           // the start of the last gap warned about
};

int RunLive(const LiveArgs& args, CommandIo io) {
  if (!(args.idle_s >= 0)) throw InputError("--idle-s: must be >= 0");
  LiveSession session(args, io);
  const auto warn = [&](const std::string& w) { session.Warn(w); };
  OdasStreamParser odas(
      args.odas, session.odas(), [&](const OdasHop& hop) { session.AddHop(hop); }, warn);
  std::optional<TumStreamParser> poses;
  std::thread pose_reader;
  std::atomic<bool> odas_done = false, poses_failed = false;
  std::exception_ptr pose_error;
  if (session.streamed()) {
    poses.emplace(
        args.pose_stream, [&](const TimedPose& pose) { session.AddPose(pose); }, warn);
    pose_reader = std::thread([&] {
      try {
        ReadByteStream("--pose-stream", args.pose_stream, 0,
                       {[&](std::string_view bytes) { poses->Feed(bytes); }, [&] { poses->End(); },
                        [&] { return odas_done.load(); }},
                       io.err);
        poses->End();
        session.EndPoses();
      } catch (...) {
        pose_error = std::current_exception();
        poses_failed = true;
      }
    });
  }
  try {
    ReadByteStream("--odas", args.odas, args.idle_s,
                   {[&](std::string_view bytes) { odas.Feed(bytes); }, [&] { odas.End(); },
                    [&] { return poses_failed.load(); }},
                   io.err);
  } catch (...) {
    odas_done = true;
    if (pose_reader.joinable()) pose_reader.join();
    throw;
  }
  odas_done = true;
  if (pose_reader.joinable()) pose_reader.join();
  if (pose_error) std::rethrow_exception(pose_error);
  odas.End();
  session.Finish(odas, poses ? &*poses : nullptr);
  return 0;
}

}  // namespace

void AddLiveCommand(CLI::App* sub, CommandIo io, CommandAction* action) {
  const auto args = BindCommand<LiveArgs>(sub, io, action, RunLive);
  AddLocalizerInputOptions(sub, &args->inputs);
  sub->add_option("--odas", args->odas,
                  "The stream: - (standard input), a file (followed as it grows) or "
                  "tcp://HOST:PORT (listen; odaslive connects, see odas-config --ssl-socket)")
      ->required();
  sub->add_option("--pose-stream", args->pose_stream,
                  "The array's poses as a stream of TUM lines (timestamp tx ty tz qx qy qz qw), "
                  "from -, a file or tcp://HOST:PORT as --odas; instead of --poses/--pose");
  sub->add_option("--max-pose-gap-s", args->max_pose_gap_s,
                  "With --pose-stream: a hop between two poses further apart than this is "
                  "skipped (no pose to rotate its directions with)")
      ->capture_default_str();
  sub->add_option("--idle-s", args->idle_s,
                  "End after this many seconds without a byte of --odas (0: only at the end of "
                  "standard input, or on SIGINT/SIGTERM)")
      ->capture_default_str();
}

}  // namespace diffloc
