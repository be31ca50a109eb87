#include "core/odas_reader.h"
#include "core/text_file.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.h"

namespace diffloc {

bool OdasReadOptions::IsValid(std::string* error) const {
  if (!std::isfinite(hop_s) || !(hop_s > 0)) {
    if (error) *error = "hop length must be positive";
    return false;
  }
  if (!std::isfinite(energy_threshold) || energy_threshold < 0 || energy_threshold > 1) {
    if (error) *error = "energy threshold must be in [0, 1]";
    return false;
  }
  if (!std::isfinite(onset_energy_threshold) || onset_energy_threshold < 0 ||
      onset_energy_threshold > 1) {
    if (error) *error = "onset energy threshold must be in [0, 1]";
    return false;
  }
  return true;
}

namespace {

constexpr double kMaxTimeStamp = 1e9;
constexpr double kMaxDelayMs = 1000.0;  // an onset's arrivals span tens of milliseconds

// Finds the end (one past the closing brace) of the JSON object starting at `begin`, honouring
// strings; npos when the text ends first.
std::size_t ObjectEnd(const std::string& text, std::size_t begin) {
  int depth = 0;
  bool in_string = false, escaped = false;
  for (std::size_t i = begin; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"')
      in_string = true;
    else if (c == '{')
      ++depth;
    else if (c == '}' && --depth == 0)
      return i + 1;
  }
  return std::string::npos;
}

double Number(const nlohmann::json& object, const char* key, const std::string& where) {
  auto it = object.find(key);
  if (it == object.end()) throw InputError(where + "missing \"" + key + "\"");
  if (!it->is_number()) throw InputError(where + "\"" + key + "\" is not a number");
  const double v = it->get<double>();
  if (!std::isfinite(v)) throw InputError(where + "\"" + key + "\" is not finite");
  return v;
}

}  // namespace

std::vector<OdasHop> ParseOdasSsl(const std::string& text, const std::string& origin,
                                  const OdasReadOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError(origin + ": " + why);
  std::vector<OdasHop> hops;
  std::size_t pos = 0;
  int line = 1;
  auto advance_to = [&](std::size_t to) {
    for (; pos < to && pos < text.size(); ++pos) line += text[pos] == '\n';
  };
  bool any = false;
  while (true) {
    // Skip separators: white space, commas and an enclosing array's brackets.
    while (pos < text.size() && (std::isspace(static_cast<unsigned char>(text[pos])) ||
                                 text[pos] == ',' || text[pos] == '[' || text[pos] == ']'))
      advance_to(pos + 1);
    if (pos >= text.size()) break;
    const std::string where = origin + ":" + std::to_string(line) + ": ";
    if (text[pos] != '{')
      throw InputError(where + "expected a JSON object, found '" + std::string(1, text[pos]) + "'");
    const std::size_t end = ObjectEnd(text, pos);
    if (end == std::string::npos)
      throw InputError(where + "truncated JSON object at the end of the file");
    nlohmann::json object;
    try {
      object = nlohmann::json::parse(text.begin() + static_cast<long>(pos),
                                     text.begin() + static_cast<long>(end));
    } catch (const nlohmann::json::exception& e) {  // syntax errors and number overflow
      throw InputError(where + "malformed JSON: " + e.what());
    }
    OdasHop hop;
    const double stamp = Number(object, "timeStamp", where);
    if (stamp < 0 || stamp != std::floor(stamp))
      throw InputError(where + "\"timeStamp\" must be a whole number >= 0");
    // 10⁹ hops are 92 days at 8 ms: more is a corrupt stream, and would overflow the integer
    // (found by fuzz_odas) or make the localizer walk through billions of empty windows.
    if (stamp > kMaxTimeStamp)
      throw InputError(where + "\"timeStamp\" " + std::to_string(stamp) + " is beyond 1e9 hops");
    hop.time_stamp = static_cast<long long>(stamp);
    hop.time_s = hop.time_stamp * options.hop_s;
    if (!hops.empty() && hop.time_stamp < hops.back().time_stamp)
      throw InputError(where + "timeStamp " + std::to_string(hop.time_stamp) +
                       " goes backwards (previous " + std::to_string(hops.back().time_stamp) + ")");
    auto src = object.find("src");
    if (src == object.end() || !src->is_array()) throw InputError(where + "missing \"src\" array");
    for (const auto& entry : *src) {
      if (!entry.is_object()) throw InputError(where + "\"src\" entries must be objects");
      const Vec3 v(Number(entry, "x", where), Number(entry, "y", where), Number(entry, "z", where));
      const double energy = Number(entry, "E", where);
      if (energy < 0 || energy > 1) throw InputError(where + "\"E\" must be in [0, 1]");
      std::optional<double> delay_ms;
      if (entry.contains("delay_ms")) {
        delay_ms = Number(entry, "delay_ms", where);
        if (*delay_ms < 0 || *delay_ms > kMaxDelayMs)
          throw InputError(where + "\"delay_ms\" " + std::to_string(*delay_ms) +
                           " must be in [0, 1000]");
      }
      std::optional<double> spread_deg;
      if (entry.contains("spread_deg")) {
        spread_deg = Number(entry, "spread_deg", where);
        if (!(*spread_deg > 0 && *spread_deg <= 90))
          throw InputError(where + "\"spread_deg\" " + std::to_string(*spread_deg) +
                           " must be in (0, 90]");
      }
      const double threshold = delay_ms ? options.onset_energy_threshold : options.energy_threshold;
      if (v.norm() < 1e-9 || energy < threshold) continue;
      hop.directions.push_back({v.normalized(), energy, delay_ms});
      hop.directions.back().spread_deg = spread_deg;
    }
    hops.push_back(std::move(hop));
    any = true;
    advance_to(end);
  }
  if (!any) throw InputError(origin + ": no ODAS frames");
  return hops;
}

std::vector<OdasHop> ReadOdasSsl(const std::filesystem::path& path,
                                 const OdasReadOptions& options) {
  return ParseOdasSsl(ReadTextFile(path), path.string(), options);
}

}  // namespace diffloc
