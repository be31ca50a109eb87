#include "bench/eval/parallel.h"
#include "core/string_format.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace diffloc {
namespace {
double NowS() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
volatile std::sig_atomic_t g_interrupt = 0;

extern "C" void OnInterrupt(int signal) {
  if (g_interrupt) {  // the second one: stop now
    std::signal(signal, SIG_DFL);
    std::raise(signal);
    return;
  }
  g_interrupt = 1;
}

}  // namespace

void InstallInterruptHandler() {
  std::signal(SIGINT, OnInterrupt);
  std::signal(SIGTERM, OnInterrupt);
}

bool InterruptRequested() { return g_interrupt != 0; }

int DefaultJobs() {
  const unsigned n = std::thread::hardware_concurrency();
  return n > 0 ? static_cast<int>(n) : 1;
}

void ParallelFor(std::size_t n, int jobs, const std::function<void(std::size_t)>& task,
                 const std::function<void(std::size_t, std::size_t)>& on_done) {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex mutex;
  std::size_t finished = 0;
  auto worker = [&] {
    while (!failed && !InterruptRequested()) {
      const std::size_t i = next++;
      if (i >= n) return;
      try {
        task(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        failed = true;
        return;
      }
      const std::lock_guard<std::mutex> lock(mutex);
      ++finished;
      if (on_done) on_done(finished, n);
    }
  };
  const int threads = std::max(1, std::min<int>(jobs, static_cast<int>(n)));
  if (threads == 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (int k = 0; k < threads; ++k) pool.emplace_back(worker);
    for (std::thread& t : pool) t.join();
  }
  if (error) std::rethrow_exception(error);
  if (finished < n && InterruptRequested()) throw Interrupted();
}

Progress::Progress(std::ostream& out, std::string label, bool enabled)
    : out_(out), label_(std::move(label)), enabled_(enabled), start_s_(NowS()) {}

void Progress::Update(std::size_t done, std::size_t total) {
  if (!enabled_ || total == 0) return;
  const double elapsed = NowS() - start_s_;
  std::string line;
  if (done > 0 && done < total) {
    const int eta = static_cast<int>(std::lround(elapsed / done * (total - done)));
    line = StringPrintf("\r%s: %zu/%zu done, ETA %dm%02ds   ", label_.c_str(), done, total,
                        eta / 60, eta % 60);
  } else {
    line = StringPrintf("\r%s: %zu/%zu done, %.0f s   ", label_.c_str(), done, total, elapsed);
  }
  out_ << line << std::flush;
  printed_ = true;
}

void Progress::Finish() {
  if (enabled_ && printed_) out_ << "\n" << std::flush;
  printed_ = false;
}

bool StderrIsTerminal() {
  const char* term = std::getenv("TERM");
  return isatty(STDERR_FILENO) && !(term && std::string(term) == "dumb");
}

}  // namespace diffloc
