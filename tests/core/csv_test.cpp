// Strict CSV reading (core/csv.cpp): the header, blank lines and '\r', and errors that name the
// file and the line.
#include "core/csv.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.h"
#include "tests/test_util.h"

namespace diffloc {
namespace {

using testing::TempDir;
using testing::WriteText;

// `read` must throw InputError whose message contains `what`.
template <class F>
void ExpectInputError(F read, const std::string& what) {
  const std::string message = testing::InputErrorMessage(read);
  EXPECT_NE(message.find(what), std::string::npos) << "expected " << what << ", got: " << message;
}

TEST(Csv, ReadsRowsSkippingBlankLinesAndCarriageReturns) {
  const TempDir dir;
  WriteText(dir / "a.csv", "t,x\r\n0.2,1.5\r\n\r\n0.4,nan\n");
  const CsvTable table = ReadCsvFile(dir / "a.csv", {"t,y", "t,x"});
  EXPECT_EQ(table.header, (std::vector<std::string>{"t", "x"}));
  ASSERT_EQ(table.rows.size(), 2u);
  EXPECT_EQ(table.rows[1], (std::vector<std::string>{"0.4", "nan"}));
  EXPECT_EQ(table.lines, (std::vector<int>{2, 4}));  // the blank line 3 is skipped
  EXPECT_EQ(table.Column("x"), 1u);
  EXPECT_EQ(CsvNumber(table.rows[0][1], "a.csv:2:", "x"), 1.5);
  EXPECT_TRUE(std::isnan(CsvNumber(table.rows[1][1], "a.csv:4:", "x", true)));
  EXPECT_TRUE(std::isnan(CsvNumber("", "a.csv:4:", "x", true)));
}

TEST(Csv, SplitFieldsKeepsEveryEmptyField) {
  using V = std::vector<std::string>;
  EXPECT_EQ(SplitFields("a,,b,"), (V{"a", "", "b", ""}));
  EXPECT_EQ(SplitFields(""), (V{""}));
  EXPECT_EQ(SplitFields(",x"), (V{"", "x"}));
  EXPECT_EQ(SplitFields("0.4/12/30", '/'), (V{"0.4", "12", "30"}));
}

TEST(Csv, ErrorsNameTheFileTheLineAndTheProblem) {
  const TempDir dir;
  const auto path = dir / "b.csv";
  WriteText(path, "t,x\n0.2,1.5\n0.4\n");
  ExpectInputError([&] { ReadCsvFile(path); }, path.string() + ":3: expected 2 fields, found 1");
  WriteText(path, "t,z\n0.2,1.5\n");
  ExpectInputError([&] { ReadCsvFile(path, {"t,x"}); },
                   path.string() + ":1: expected the header 't,x'");
  ExpectInputError([&] { ReadCsvFile(path).Column("x"); }, "no column 'x'");
  ExpectInputError([&] { ReadCsvFile(dir / "missing.csv"); }, "missing.csv");
  WriteText(path, "");
  ExpectInputError([&] { ReadCsvFile(path); }, path.string() + ": empty file");
  ExpectInputError([&] { CsvNumber("1.5m", "b.csv:2:", "x"); }, "'1.5m' is not a number");
  ExpectInputError([&] { CsvNumber("nan", "b.csv:2: ", "x"); }, "b.csv:2: x: 'nan' is not finite");
  ExpectInputError([&] { CsvNumber("inf", "b.csv:2: ", "x"); }, "b.csv:2: x: 'inf' is not finite");
}

TEST(Csv, SourceIdsAreWholeNumbersAndRowsComeByTimeThenSource) {
  EXPECT_EQ(CsvSourceId("3", "a.csv:2: ", 4), 3);
  ExpectInputError([] { CsvSourceId("4", "a.csv:2: ", 4); },
                   "a.csv:2: source: must be a whole number from 0 to 3");
  ExpectInputError([] { CsvSourceId("1.5", "a.csv:2: ", 4); }, "whole number");
  ExpectInputError([] { CsvSourceId("-1", "a.csv:2: ", 4); }, "whole number");
  CheckTimeThenSource(0.1, 1, 0.1, 0, "a.csv:3: ");  // the next source at one time
  CheckTimeThenSource(0.2, 0, 0.1, 3, "a.csv:3: ");  // a later time starts again at any source
  ExpectInputError([] { CheckTimeThenSource(0.1, 0, 0.1, 0, "a.csv:3: "); },
                   "a.csv:3: source must increase within one time");
  ExpectInputError([] { CheckTimeThenSource(0.05, 2, 0.1, 0, "a.csv:3: "); },
                   "a.csv:3: t must not decrease");
}

}  // namespace
}  // namespace diffloc
