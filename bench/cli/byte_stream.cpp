#include "bench/cli/byte_stream.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <memory>
#include <mutex>

#include "core/error.h"

namespace diffloc {
namespace {

volatile std::sig_atomic_t stop_requested = 0;
extern "C" void RequestStop(int) { stop_requested = 1; }

// SIGINT and SIGTERM set stop_requested while any stream is read: the first reader installs the
// handlers, the last puts the previous ones back.
class StopSignals {
 public:
  StopSignals() {
    const std::lock_guard<std::mutex> lock(Mutex());
    if (readers_++ > 0) return;
    stop_requested = 0;
    int_ = std::signal(SIGINT, RequestStop);
    term_ = std::signal(SIGTERM, RequestStop);
  }
  ~StopSignals() {
    const std::lock_guard<std::mutex> lock(Mutex());
    if (--readers_ > 0) return;
    std::signal(SIGINT, int_);
    std::signal(SIGTERM, term_);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  static std::mutex& Mutex() {
    static std::mutex m;
    return m;
  }
  static inline int readers_ = 0;
  static inline void (*int_)(int) = nullptr;
  static inline void (*term_)(int) = nullptr;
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

// Whether `fd` has bytes (or an end) within `ms`.
bool Readable(int fd, int ms) {
  pollfd p{fd, POLLIN, 0};
  return ::poll(&p, 1, ms) > 0;
}

int ListenOn(const std::string& where) {
  const std::string hostport = where.substr(where.find("tcp://") + 6);
  const std::size_t colon = hostport.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == hostport.size())
    throw InputError(where + ": expected tcp://HOST:PORT");
  const std::string host = hostport.substr(0, colon), port = hostport.substr(colon + 1);
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_PASSIVE | AI_NUMERICSERV;
  addrinfo* found = nullptr;
  if (const int e = ::getaddrinfo(host.c_str(), port.c_str(), &hints, &found); e != 0)
    throw InputError(where + ": " + ::gai_strerror(e));
  std::unique_ptr<addrinfo, void (*)(addrinfo*)> guard(found, ::freeaddrinfo);
  Fd s(::socket(found->ai_family, found->ai_socktype, found->ai_protocol));
  if (s.fd < 0) throw InputError(where + ": socket: " + std::strerror(errno));
  const int yes = 1;
  ::setsockopt(s.fd, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  if (::bind(s.fd, found->ai_addr, found->ai_addrlen) != 0 || ::listen(s.fd, 1) != 0)
    throw InputError(where + ": cannot listen: " + std::strerror(errno));
  const int fd = s.fd;
  s.fd = -1;
  return fd;
}

}  // namespace

void ReadByteStream(const std::string& option, const std::string& source, double idle_s,
                    const ByteStreamEvents& events, std::ostream& notes) {
  const StopSignals signals;
  const bool tcp = source.rfind("tcp://", 0) == 0;
  const bool piped = source == "-";
  Fd listener(tcp ? ListenOn(option + " " + source) : -1);
  Fd input(piped ? 0 : -1);
  if (!tcp && !piped) {
    input.Reset(::open(source.c_str(), O_RDONLY));
    if (input.fd < 0) throw InputError(option + " " + source + ": " + std::strerror(errno));
  }
  char buffer[1 << 16];
  auto last_bytes = std::chrono::steady_clock::now();
  const auto idle = [&] {
    return idle_s > 0 &&
           std::chrono::duration<double>(std::chrono::steady_clock::now() - last_bytes).count() >=
               idle_s;
  };
  while (!stop_requested && !idle() && !(events.stop && events.stop())) {
    if (tcp && input.fd < 0) {
      if (Readable(listener.fd, 100)) {
        input.Reset(::accept(listener.fd, nullptr, nullptr));
        if (input.fd >= 0) notes << "diffloc: " << source << ": connected\n";
        last_bytes = std::chrono::steady_clock::now();
      }
      continue;
    }
    // A regular file at its end reads 0 bytes at once: wait before asking again.
    if (!piped && !tcp) {
      const ssize_t n = ::read(input.fd, buffer, sizeof buffer);
      if (n > 0) {
        events.bytes(std::string_view(buffer, static_cast<std::size_t>(n)));
        last_bytes = std::chrono::steady_clock::now();
      } else {
        ::usleep(20000);
      }
      continue;
    }
    if (!Readable(input.fd, 100)) continue;
    const ssize_t n = ::read(input.fd, buffer, sizeof buffer);
    if (n > 0) {
      events.bytes(std::string_view(buffer, static_cast<std::size_t>(n)));
      last_bytes = std::chrono::steady_clock::now();
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    events.ended();  // the pipe closed or the connection dropped
    if (piped) break;
    notes << "diffloc: " << source << ": connection closed; waiting for the next\n";
    input.Reset();
  }
}

}  // namespace diffloc
