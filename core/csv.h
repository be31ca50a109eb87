// diffloc: strict reading of the comma-separated files diffloc writes (estimates.csv, truth.csv,
// the suite's tables): a header line, then rows of as many fields; errors name file and line.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace diffloc {

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lines;  // each row's line number in the file (1 = the header)

  // The index of a column; throws InputError naming the file when there is none.
  std::size_t Column(const std::string& name) const;
  // "ORIGIN:LINE: " of row `row`, to start an error message about it.
  std::string Where(std::size_t row) const {
    return origin + ":" + std::to_string(lines[row]) + ": ";
  }
  std::string origin;
};

// Reads `path`. When `headers` is not empty the header line must equal one of them. Blank lines
// are skipped, a trailing '\r' dropped. Throws InputError "FILE:LINE: …" for a missing or empty
// file, another header, or a row with another number of fields.
CsvTable ReadCsvFile(const std::filesystem::path& path,
                     const std::vector<std::string>& headers = {});

// The same from text in memory; `origin` names it in messages.
CsvTable ParseCsv(const std::string& text, const std::string& origin,
                  const std::vector<std::string>& headers = {});

// The fields of `text` between separators, empty ones included: "a,,b," gives a, "", b, "";
// "" gives one empty field. For the fields of a row and of a value such as "x,y,z".
std::vector<std::string> SplitFields(const std::string& text, char separator = ',');

// A field as a finite number; an empty field or "nan" is NaN when `allow_missing`. Throws
// InputError "WHERE NAME: 'text' is not a number".
double CsvNumber(const std::string& text, const std::string& where, const std::string& name,
                 bool allow_missing = false);

// A source id field: a whole number in [0, limit). Throws InputError
// "WHERE source: must be a whole number from 0 to LIMIT−1".
int CsvSourceId(const std::string& text, const std::string& where, int limit);

// Rows come by time, then by source id within one time: throws InputError "WHERE t must not
// decrease" or "WHERE source must increase within one time" unless (t, source) follows the previous
// row's (last_t, last_source).
void CheckTimeThenSource(double t, int source, double last_t, int last_source,
                         const std::string& where);

}  // namespace diffloc
