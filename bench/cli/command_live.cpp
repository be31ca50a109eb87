// `diffloc live --mesh M (--pose … | --poses P) --odas SRC`: the localizer on a stream of ODAS
// SSL JSON — standard input (`-`), a file followed as it grows, or `tcp://HOST:PORT`, where diffloc
// listens and odaslive connects as its SSL sink (`odas-config --ssl-socket HOST:PORT`). One JSON
// line per window, flushed as soon as the window closes:
//   {"t":…,"x":…,"y":…,"z":…,"converged":…,"axis_m":…,"ess":…}   (x, y, z null without an estimate)
// Faults are expected (DESIGN §9): a malformed, truncated or out-of-order object is skipped with a
// warning naming its byte offset (core/odas_stream.h); a connection that drops is waited for
// again; a hop outside the poses is skipped with a warning (its window gets no directions).
// SIGINT and SIGTERM end the stream: the open window is stepped and written, and live exits 0.
#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <memory>
#include <nlohmann/json.hpp>

#include "bench/cli/command.h"
#include "bench/cli/localizer_inputs.h"
#include "core/error.h"
#include "core/odas_stream.h"

namespace diffloc {
namespace {

volatile std::sig_atomic_t stop_requested = 0;
extern "C" void RequestStop(int) { stop_requested = 1; }

// SIGINT and SIGTERM set stop_requested while a stream is read; the previous handlers come back.
class StopSignals {
 public:
  StopSignals() {
    stop_requested = 0;
    int_ = std::signal(SIGINT, RequestStop);
    term_ = std::signal(SIGTERM, RequestStop);
  }
  ~StopSignals() {
    std::signal(SIGINT, int_);
    std::signal(SIGTERM, term_);
  }

 private:
  void (*int_)(int);
  void (*term_)(int);
};

// A file descriptor closed on scope exit.
struct Fd {
  int fd = -1;
  explicit Fd(int f = -1) : fd(f) {}
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  ~Fd() {
    if (fd > 2) ::close(fd);
  }
  void Reset(int f = -1) {
    if (fd > 2) ::close(fd);
    fd = f;
  }
};

struct LiveArgs {
  LocalizerInputArgs inputs;
  std::string odas;
  double idle_s = 0;
};

// Whether `fd` has bytes (or an end) within `ms`.
bool Readable(int fd, int ms) {
  pollfd p{fd, POLLIN, 0};
  return ::poll(&p, 1, ms) > 0;
}

int ListenOn(const std::string& where) {
  const std::string hostport = where.substr(6);  // after tcp://
  const std::size_t colon = hostport.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == hostport.size())
    throw InputError("--odas " + where + ": expected tcp://HOST:PORT");
  const std::string host = hostport.substr(0, colon), port = hostport.substr(colon + 1);
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_PASSIVE | AI_NUMERICSERV;
  addrinfo* found = nullptr;
  if (const int e = ::getaddrinfo(host.c_str(), port.c_str(), &hints, &found); e != 0)
    throw InputError("--odas " + where + ": " + ::gai_strerror(e));
  std::unique_ptr<addrinfo, void (*)(addrinfo*)> guard(found, ::freeaddrinfo);
  Fd s(::socket(found->ai_family, found->ai_socktype, found->ai_protocol));
  if (s.fd < 0) throw InputError("--odas " + where + ": socket: " + std::strerror(errno));
  const int yes = 1;
  ::setsockopt(s.fd, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  if (::bind(s.fd, found->ai_addr, found->ai_addrlen) != 0 || ::listen(s.fd, 1) != 0)
    throw InputError("--odas " + where + ": cannot listen: " + std::strerror(errno));
  const int fd = s.fd;
  s.fd = -1;
  return fd;
}

int RunLive(const LiveArgs& args, CommandIo io) {
  if (!(args.idle_s >= 0)) throw InputError("--idle-s: must be >= 0");
  LocalizerInputs in = LoadLocalizerInputs(args.inputs, io.err);
  Localizer localizer(in.mesh, in.options);
  long long windows = 0, estimates = 0, hops_outside = 0;
  LocalizerStream stream(&localizer, &in.poses, [&](const WindowEstimate& e) {
    nlohmann::ordered_json line;
    line["t"] = std::round(e.t * 1e6) / 1e6;  // the window centre, without binary noise
    for (int i = 0; i < 3; ++i)
      line[std::string(1, "xyz"[i])] =
          e.converged ? nlohmann::ordered_json(e.position[i]) : nlohmann::ordered_json(nullptr);
    line["converged"] = e.converged;
    line["axis_m"] = e.axis_m;
    line["ess"] = e.ess;
    io.out << line.dump() << std::endl;  // flushed: the robot reads it now
    ++windows;
    estimates += e.converged;
  });
  const auto warn = [&](const std::string& w) { io.err << "diffloc live: " << w << std::endl; };
  OdasStreamParser parser(
      args.odas, in.odas,
      [&](const OdasHop& hop) {
        try {
          stream.Add(hop);
        } catch (const InputError& e) {
          ++hops_outside;
          warn(args.odas + ": timeStamp " + std::to_string(hop.time_stamp) + ": " + e.what() +
               "; skipped");
        }
      },
      warn);

  const StopSignals signals;
  const bool tcp = args.odas.rfind("tcp://", 0) == 0;
  const bool piped = args.odas == "-";
  Fd listener(tcp ? ListenOn(args.odas) : -1);
  Fd source(piped ? 0 : -1);
  if (!tcp && !piped) {
    source.Reset(::open(args.odas.c_str(), O_RDONLY));
    if (source.fd < 0) throw InputError("--odas " + args.odas + ": " + std::strerror(errno));
  }
  char buffer[1 << 16];
  auto last_bytes = std::chrono::steady_clock::now();
  const auto idle = [&] {
    return args.idle_s > 0 &&
           std::chrono::duration<double>(std::chrono::steady_clock::now() - last_bytes).count() >=
               args.idle_s;
  };
  while (!stop_requested && !idle()) {
    if (tcp && source.fd < 0) {
      if (Readable(listener.fd, 100)) {
        source.Reset(::accept(listener.fd, nullptr, nullptr));
        if (source.fd >= 0) io.err << "diffloc live: " << args.odas << ": connected\n";
        last_bytes = std::chrono::steady_clock::now();
      }
      continue;
    }
    // A regular file at its end reads 0 bytes at once: wait before asking again.
    if (!piped && !tcp) {
      const ssize_t n = ::read(source.fd, buffer, sizeof buffer);
      if (n > 0) {
        parser.Feed(std::string_view(buffer, static_cast<std::size_t>(n)));
        last_bytes = std::chrono::steady_clock::now();
      } else {
        ::usleep(20000);
      }
      continue;
    }
    if (!Readable(source.fd, 100)) continue;
    const ssize_t n = ::read(source.fd, buffer, sizeof buffer);
    if (n > 0) {
      parser.Feed(std::string_view(buffer, static_cast<std::size_t>(n)));
      last_bytes = std::chrono::steady_clock::now();
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    parser.End();  // the pipe closed or the connection dropped
    if (piped) break;
    io.err << "diffloc live: " << args.odas << ": connection closed; waiting for the next\n";
    source.Reset();
  }
  parser.End();
  stream.Finish();
  io.err << "diffloc live: " << parser.bytes() << " bytes, " << parser.objects_used()
         << " objects used, " << parser.objects_skipped() << " skipped, " << hops_outside
         << " outside the poses; " << windows << " windows, " << estimates << " estimates\n";
  return 0;
}

}  // namespace

void RegisterLiveCommand(CLI::App& app, CommandIo io, CommandAction* action) {
  auto args = std::make_shared<LiveArgs>();
  CLI::App* sub = app.add_subcommand(
      "live", "Localize from a stream of ODAS SSL JSON, one JSON line per window as it closes");
  AddLocalizerInputOptions(sub, &args->inputs);
  sub->add_option("--odas", args->odas,
                  "The stream: - (standard input), a file (followed as it grows) or "
                  "tcp://HOST:PORT (listen; odaslive connects, see odas-config --ssl-socket)")
      ->required();
  sub->add_option("--idle-s", args->idle_s,
                  "End after this many seconds without a byte (0: only at the end of standard "
                  "input, or on SIGINT/SIGTERM)")
      ->capture_default_str();
  sub->callback([=] { *action = [=] { return RunLive(*args, io); }; });
}

}  // namespace diffloc
