// The README's results table (bench --readme): the generated section is replaced and nothing else,
// a file without its markers is refused, and the repository's README holds results/' table.
#include <gtest/gtest.h>

#include "bench/eval/suite.h"
#include "core/error.h"
#include "tests/test_util.h"

namespace diffloc {
namespace {

const std::string kBegin = std::string(kGeneratedBegin) + " from X -->\n";
const std::string kEnd = std::string(kGeneratedEnd) + "\n";

TEST(ReadmeTable, OnlyTheGeneratedSectionIsReplaced) {
  const std::string text = "# T\n\nbefore\n" + kBegin + "old\nrows\n" + kEnd + "after\n";
  EXPECT_EQ(WithGeneratedSection(text, "R.md", "| new |\n"),
            "# T\n\nbefore\n" + kBegin + "| new |\n" + kEnd + "after\n");
  // Again: the same text (the markers stay).
  const std::string once = WithGeneratedSection(text, "R.md", "x\n");
  EXPECT_EQ(WithGeneratedSection(once, "R.md", "x\n"), once);
  EXPECT_THROW(WithGeneratedSection("# T\n" + kBegin, "R.md", ""), InputError);
  EXPECT_THROW(WithGeneratedSection(kEnd + kBegin, "R.md", ""), InputError);
  try {
    WithGeneratedSection("# nothing\n", "R.md", "");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("R.md: no generated section"), std::string::npos);
  }
}

// The numbers the README quotes are results/' own: its table is results/readme_table.md as the
// main command last wrote it (run `bash scripts/diffloc.sh main` after a change to the results).
TEST(ReadmeTable, TheReadmeHoldsTheResultsTable) {
  const std::filesystem::path root = DIFFLOC_SOURCE_DIR;
  const std::string readme = testing::ReadText(root / "README.md");
  const std::string table = testing::ReadText(root / "results" / "readme_table.md");
  EXPECT_EQ(WithGeneratedSection(readme, "README.md", table), readme);
  EXPECT_NE(table.find("| static-clap-nlos |"), std::string::npos) << table;
}

}  // namespace
}  // namespace diffloc
