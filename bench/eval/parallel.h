// diffloc: running independent tasks on several threads, with progress on a terminal.
#pragma once

#include <cstddef>
#include <functional>
#include <ostream>
#include <stdexcept>
#include <string>

namespace diffloc {

// The default --jobs: the machine's cores (at least 1).
int DefaultJobs();

// Runs task(0) … task(n − 1) on `jobs` threads (tasks are taken in order; each must write only
// its own output). Results do not depend on `jobs`. The first exception a task throws is
// rethrown here after every started task has finished; no new task starts after it, nor after
// an interrupt (then Interrupted is thrown).
// `on_done(finished, n)` is called (under a lock) after each task.
void ParallelFor(std::size_t n, int jobs, const std::function<void(std::size_t)>& task,
                 const std::function<void(std::size_t, std::size_t)>& on_done = {});

// A one-line progress report "LABEL: k/n done, ETA 1m05s" rewritten in place on a terminal;
// silent when `enabled` is false (a pipe, CI).
class Progress {
 public:
  Progress(std::ostream& out, std::string label, bool enabled);
  void Update(std::size_t done, std::size_t total);
  void Finish();  // ends the line

 private:
  std::ostream& out_;
  std::string label_;
  bool enabled_;
  double start_s_;
  bool printed_ = false;
};

// SIGINT and SIGTERM: the first one asks the running tasks to finish and no new one to start
// (ParallelFor then throws Interrupted); a second one ends the program at once. Installed by the
// commands that run many tasks (bench, run, sweep).
void InstallInterruptHandler();
bool InterruptRequested();

// Thrown by ParallelFor after an interrupt, once the started tasks have finished; the command
// line exits with 130.
class Interrupted : public std::runtime_error {
 public:
  Interrupted() : std::runtime_error("interrupted") {}
};

// True when standard error is a terminal (and TERM is not "dumb").
bool StderrIsTerminal();

}  // namespace diffloc
