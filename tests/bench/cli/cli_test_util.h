// The `diffloc` command line run in-process, as the CLI tests call it.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <utility>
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

// `prefix` and then each case's arguments must exit with code 2 and a message on standard error
// that contains the case's text (the file, line or key and what is wrong).
using BadInputCases = std::vector<std::pair<std::vector<std::string>, std::string>>;
inline void ExpectExitTwoNaming(const BadInputCases& cases,
                                const std::vector<std::string>& prefix = {}) {
  for (const auto& [args, expected] : cases) {
    std::vector<std::string> full = prefix;
    full.insert(full.end(), args.begin(), args.end());
    const CliResult r = RunDiffloc(full);
    EXPECT_EQ(r.code, 2) << expected << "\n" << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
  }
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

// A 7 x 7 x 3 m room with a 2 x 1 x 2 m box, as an OBJ whose coordinates are multiples of 0.5 m
// times `unit` (1 for metres, 1000 for millimetres): multiples of 0.5 survive × 0.001 exactly.
inline std::string RoomObj(double unit) {
  std::ostringstream obj;
  auto box = [&](double x0, double y0, double z0, double x1, double y1, double z1, int base) {
    for (int i = 0; i < 8; ++i)
      obj << "v " << unit * (i & 1 ? x1 : x0) << " " << unit * (i & 2 ? y1 : y0) << " "
          << unit * (i & 4 ? z1 : z0) << "\n";
    // Quads of the cube's six faces (vertex bits: x = 1, y = 2, z = 4), wound outwards.
    const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& f : faces)
      obj << "f " << base + f[0] << " " << base + f[1] << " " << base + f[2] << " " << base + f[3]
          << "\n";
  };
  box(0, 0, 0, 7, 7, 3, 1);
  box(2.5, 3, 0, 4.5, 4, 2, 9);
  return obj.str();
}

}  // namespace diffloc::testing
