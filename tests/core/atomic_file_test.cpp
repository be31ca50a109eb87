// Atomic result files (core/atomic_file.cpp): a file appears whole or not at all, and no
// temporary file is left behind either way.
#include "core/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "core/error.h"
#include "tests/test_util.h"

namespace diffloc {
namespace {

using testing::ReadText;
using testing::TempDir;

int FilesIn(const std::filesystem::path& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
  return n;
}

TEST(AtomicFile, WritesAndReplacesWholeFilesLeavingNoTemporary) {
  const TempDir dir;
  WriteFileAtomically(dir / "r.csv", "a,b\n1,2\n");
  EXPECT_EQ(ReadText(dir / "r.csv"), "a,b\n1,2\n");
  WriteFileAtomically(dir / "r.csv", "c\n");
  EXPECT_EQ(ReadText(dir / "r.csv"), "c\n");
  WriteFileAtomically(dir / "m.obj", [](const std::filesystem::path& tmp) {
    EXPECT_NE(tmp.filename(), "m.obj");  // the writer never sees the final name
    std::ofstream(tmp) << "v 0 0 0\n";
  });
  EXPECT_EQ(ReadText(dir / "m.obj"), "v 0 0 0\n");
  EXPECT_EQ(FilesIn(dir.path()), 2);
}

TEST(AtomicFile, AFailedWriterKeepsTheOldFileAndAnUnwritableFolderIsAnInputError) {
  const TempDir dir;
  WriteFileAtomically(dir / "r.csv", "old\n");
  EXPECT_THROW(WriteFileAtomically(dir / "r.csv",
                                   [](const std::filesystem::path& tmp) {
                                     std::ofstream(tmp) << "half";
                                     throw std::runtime_error("writer failed");
                                   }),
               std::runtime_error);
  EXPECT_EQ(ReadText(dir / "r.csv"), "old\n");
  EXPECT_EQ(FilesIn(dir.path()), 1);
  EXPECT_THROW(WriteFileAtomically(dir / "no" / "such" / "r.csv", "x"), InputError);
}

}  // namespace
}  // namespace diffloc
