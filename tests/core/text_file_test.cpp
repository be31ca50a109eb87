// Reading whole text files (core/text_file.cpp): the exact bytes, and a missing file or a folder
// named as such.
#include "core/text_file.h"

#include <gtest/gtest.h>

#include <string>

#include "core/error.h"
#include "tests/test_util.h"

namespace diffloc {
namespace {

using testing::TempDir;
using testing::WriteText;

TEST(TextFile, ReadsTheExactBytesAndNamesAMissingFile) {
  const TempDir dir;
  const std::string bytes("a\r\nb\0c\n", 7);
  WriteText(dir / "t.txt", bytes);
  EXPECT_EQ(ReadTextFile(dir / "t.txt"), bytes);
  WriteText(dir / "empty.txt", "");
  EXPECT_EQ(ReadTextFile(dir / "empty.txt"), "");
  for (const auto& path : {dir / "none.txt", dir.path()}) {
    try {
      ReadTextFile(path);
      ADD_FAILURE() << "read " << path;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), path.string() + ": no such file");
    }
  }
}

}  // namespace
}  // namespace diffloc
