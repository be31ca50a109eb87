// diffloc: printf-style formatting into a std::string of whatever length the text needs (no
// fixed buffers that a long path or a large number could truncate).
#pragma once

#include <string>

namespace diffloc {

// The text `format` and its arguments give, as std::snprintf would write it.
std::string StringPrintf(const char* format, ...) __attribute__((format(printf, 1, 2)));

// The shortest text that reads back as the same double (0.06, not 0.059999999999999998).
std::string ShortestNumber(double value);

}  // namespace diffloc
