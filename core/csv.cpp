#include "core/csv.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.h"
#include "core/text_file.h"

namespace diffloc {

std::vector<std::string> SplitFields(const std::string& text, char separator) {
  std::vector<std::string> fields(1);
  for (const char ch : text) {
    if (ch == separator) {
      fields.emplace_back();
    } else {
      fields.back() += ch;
    }
  }
  return fields;
}

std::size_t CsvTable::Column(const std::string& name) const {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) throw InputError(origin + ": no column '" + name + "'");
  return static_cast<std::size_t>(it - header.begin());
}

CsvTable ReadCsvFile(const std::filesystem::path& path, const std::vector<std::string>& headers) {
  return ParseCsv(ReadTextFile(path), path.string(), headers);
}

CsvTable ParseCsv(const std::string& text, const std::string& origin,
                  const std::vector<std::string>& headers) {
  const std::filesystem::path path = origin;  // names the text in messages
  std::istringstream in(text);
  CsvTable table;
  table.origin = origin;
  std::string line;
  if (!std::getline(in, line)) throw InputError(path.string() + ": empty file");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (!headers.empty() && std::find(headers.begin(), headers.end(), line) == headers.end())
    throw InputError(path.string() + ":1: expected the header '" + headers.front() + "'");
  table.header = SplitFields(line);
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> fields = SplitFields(line);
    if (fields.size() != table.header.size())
      throw InputError(path.string() + ":" + std::to_string(number) + ": expected " +
                       std::to_string(table.header.size()) + " fields, found " +
                       std::to_string(fields.size()));
    table.rows.push_back(std::move(fields));
    table.lines.push_back(number);
  }
  return table;
}

double CsvNumber(const std::string& text, const std::string& where, const std::string& name,
                 bool allow_missing) {
  if (allow_missing && (text.empty() || text == "nan")) return NAN;
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used != text.size()) throw std::invalid_argument(text);
    if (!std::isfinite(v)) throw InputError(where + name + ": '" + text + "' is not finite");
    return v;
  } catch (const std::invalid_argument&) {
    throw InputError(where + name + ": '" + text + "' is not a number");
  } catch (const std::out_of_range&) {
    throw InputError(where + name + ": '" + text + "' is out of range");
  }
}

int CsvSourceId(const std::string& text, const std::string& where, int limit) {
  const double id = CsvNumber(text, where, "source");
  if (!(id >= 0 && id < limit && id == std::floor(id)))
    throw InputError(where + "source: must be a whole number from 0 to " +
                     std::to_string(limit - 1));
  return static_cast<int>(id);
}

void CheckTimeThenSource(double t, int source, double last_t, int last_source,
                         const std::string& where) {
  if (t < last_t) throw InputError(where + "t must not decrease");
  if (t == last_t && source <= last_source)
    throw InputError(where + "source must increase within one time");
}

}  // namespace diffloc
