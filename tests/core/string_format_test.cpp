// StringPrintf: printf's text, whatever its length (the fixed buffers it replaced truncated).
#include "core/string_format.h"

#include <gtest/gtest.h>

#include <string>

namespace diffloc {
namespace {

TEST(StringPrintf, FormatsAsPrintfAndNeverTruncates) {
  EXPECT_EQ(StringPrintf("%.3f,%d,%s", 1.23456, 7, "x"), "1.235,7,x");
  EXPECT_EQ(StringPrintf("%s", ""), "");
  const std::string path(5000, 'p');  // longer than any buffer it replaced
  const std::string text = StringPrintf("%s: %.1f m", path.c_str(), 9000.0);
  EXPECT_EQ(text.size(), 5000u + 10u);
  EXPECT_EQ(text.substr(5000), ": 9000.0 m");
}

}  // namespace
}  // namespace diffloc
