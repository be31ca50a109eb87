// The `diffloc` command line run in-process, as the CLI tests call it.
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "bench/cli/cli.h"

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

}  // namespace diffloc::testing
