// The `diffloc` command line run in-process, as the CLI tests call it.
#pragma once

#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "bench/cli/cli.h"
#include "sim/array_signal.h"
#include "sim/mic_array.h"

namespace diffloc::testing {

struct CliResult {
  int code;
  std::string out, err;
};

inline CliResult RunDiffloc(std::vector<std::string> args) {
  args.insert(args.begin(), "diffloc");
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  const int code = RunCli(static_cast<int>(argv.size()), argv.data(), out, err);
  return {code, out.str(), err.str()};
}

// Two seconds of `array` hearing two claps (20 ms of smoothed white noise at 0.4 s and 1.2 s) as a
// plane wave from `from`, plus sensor noise, at `fs` Hz.
inline Channels TwoClapRecording(const MicArray& array, const Vec3& from, int fs) {
  const int n = 2 * fs;
  Channels channels(array.size(), std::vector<double>(n, 0.0));
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  for (double t0 : {0.4, 1.2}) {
    std::vector<double> clap(fs / 50);  // 20 ms, smoothed white noise (little energy near fs/2)
    double prev = 0;
    for (double& v : clap) prev = v = 0.5 * (prev + g(rng));
    for (int m = 0; m < array.size(); ++m) {
      const long long start = std::lround(t0 * fs - array.positions[m].dot(from) / 343.0 * fs);
      for (std::size_t i = 0; i < clap.size(); ++i) channels[m][start + i] += 0.3 * clap[i];
    }
  }
  for (auto& c : channels)
    for (double& v : c) v += 1e-3 * g(rng);
  return channels;
}

}  // namespace diffloc::testing
