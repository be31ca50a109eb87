// diffloc: the `diffloc` command line (DESIGN §9).
#pragma once

#include <ostream>

namespace diffloc {

// Parses and runs one `diffloc` command. Output goes to `out`, messages to `err`.
// Returns the exit code: 0 ok, 2 bad input (a message names the file or option and what is
// wrong), 1 internal error. Never throws.
int RunCli(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace diffloc
