#include "scenarios/yaml_reader.h"

#include <cmath>

namespace diffloc {

YamlMap::YamlMap(const YAML::Node& node, std::string origin, std::string path)
    : node_(node), origin_(std::move(origin)), path_(std::move(path)) {
  if (node_ && !node_.IsNull() && !node_.IsMap())
    throw InputError(Where(node_) + (path_.empty() ? "the scenario" : path_) +
                     ": expected a mapping");
  if (node_ && node_.IsMap()) {
    std::set<std::string> seen;
    for (const auto& kv : node_)
      if (!seen.insert(kv.first.Scalar()).second)
        throw InputError(Where(kv.first) + Qualified(kv.first.Scalar()) + ": duplicate key");
  }
}

std::string YamlMap::Where(const YAML::Node& node) const {
  const YAML::Mark mark = node ? node.Mark() : YAML::Mark::null_mark();
  if (mark.line < 0) return origin_ + ": ";
  return origin_ + ":" + std::to_string(mark.line + 1) + ": ";
}

std::string YamlMap::Qualified(const std::string& key) const {
  if (path_.empty()) return key;
  return key.empty() ? path_ : path_ + "." + key;
}

void YamlMap::Fail(const std::string& key, const std::string& what) const {
  // Chosen by construction, never by assignment: assigning to a YAML::Node that refers to the
  // map would overwrite the map itself with the key's value.
  const bool at_key = !key.empty() && node_ && node_.IsMap() && node_[key];
  const YAML::Node at = at_key ? node_[key] : node_;
  throw InputError(Where(at) + Qualified(key) + ": " + what);
}

bool YamlMap::Has(const std::string& key) const {
  return node_ && node_.IsMap() && static_cast<bool>(node_[key]);
}

bool YamlMap::IsScalar(const std::string& key) const { return Has(key) && node_[key].IsScalar(); }

std::optional<YAML::Node> YamlMap::Get(const std::string& key) {
  used_.insert(key);
  if (!Has(key)) return std::nullopt;
  return node_[key];
}

double YamlMap::ToNumber(const YAML::Node& node, const std::string& key) const {
  if (!node.IsScalar()) Fail(key, "expected a number");
  double value = 0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    Fail(key, "'" + node.Scalar() + "' is not a number");
  }
  if (!std::isfinite(value)) Fail(key, "'" + node.Scalar() + "' is not a finite number");
  return value;
}

double YamlMap::Number(const std::string& key, double fallback) {
  const std::optional<YAML::Node> found = Get(key);
  return found ? ToNumber(*found, key) : fallback;
}

int YamlMap::Integer(const std::string& key, int fallback) {
  const std::optional<YAML::Node> found = Get(key);
  if (!found) return fallback;
  const YAML::Node& n = *found;
  const double v = ToNumber(n, key);
  if (v != std::floor(v) || std::abs(v) > 1e9) Fail(key, "expected a whole number");
  return static_cast<int>(v);
}

std::uint64_t YamlMap::Unsigned(const std::string& key, std::uint64_t fallback) {
  const std::optional<YAML::Node> found = Get(key);
  if (!found) return fallback;
  const YAML::Node& n = *found;
  if (!n.IsScalar()) Fail(key, "expected a whole number");
  try {
    const long long v = n.as<long long>();
    if (v < 0) Fail(key, "must not be negative");
    return static_cast<std::uint64_t>(v);
  } catch (const YAML::Exception&) {
    Fail(key, "'" + n.Scalar() + "' is not a whole number");
  }
}

bool YamlMap::Boolean(const std::string& key, bool fallback) {
  const std::optional<YAML::Node> found = Get(key);
  if (!found) return fallback;
  const YAML::Node& n = *found;
  try {
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    Fail(key, "expected true or false");
  }
}

std::string YamlMap::String(const std::string& key, const std::string& fallback,
                            const std::vector<std::string>& allowed) {
  const std::optional<YAML::Node> found = Get(key);
  if (!found) return fallback;
  const YAML::Node& n = *found;
  if (!n.IsScalar()) Fail(key, "expected a string");
  const std::string v = n.Scalar();
  if (!allowed.empty()) {
    bool ok = false;
    std::string list;
    for (const std::string& a : allowed) {
      ok |= a == v;
      list += (list.empty() ? "" : ", ") + a;
    }
    if (!ok) Fail(key, "'" + v + "' is not one of " + list);
  }
  return v;
}

Vec3 YamlMap::Vector3(const std::string& key, const Vec3& fallback) {
  const std::optional<YAML::Node> found = Get(key);
  if (!found) return fallback;
  const YAML::Node& n = *found;
  if (!n.IsSequence() || n.size() != 3) Fail(key, "expected [x, y, z]");
  return {ToNumber(n[0], key), ToNumber(n[1], key), ToNumber(n[2], key)};
}

Eigen::Vector2d YamlMap::Vector2(const std::string& key, const Eigen::Vector2d& fallback) {
  const std::optional<YAML::Node> found = Get(key);
  if (!found) return fallback;
  const YAML::Node& n = *found;
  if (!n.IsSequence() || n.size() != 2) Fail(key, "expected [x, y]");
  return {ToNumber(n[0], key), ToNumber(n[1], key)};
}

std::vector<Vec3> YamlMap::Vector3List(const std::string& key) {
  std::vector<Vec3> out;
  for (const auto& row : NumberRows(key, 3)) out.emplace_back(row[0], row[1], row[2]);
  return out;
}

std::vector<std::vector<double>> YamlMap::NumberRows(const std::string& key, std::size_t width) {
  const std::optional<YAML::Node> found = Get(key);
  std::vector<std::vector<double>> out;
  if (!found) return out;
  const YAML::Node& n = *found;
  if (!n.IsSequence()) Fail(key, "expected a list");
  for (const YAML::Node& row : n) {
    if (!row.IsSequence() || row.size() != width)
      throw InputError(Where(row) + Qualified(key) + ": each entry must be a list of " +
                       std::to_string(width) + " numbers");
    std::vector<double> values;
    for (const YAML::Node& v : row) values.push_back(ToNumber(v, key));
    out.push_back(values);
  }
  return out;
}

YamlMap YamlMap::Map(const std::string& key) {
  const std::optional<YAML::Node> found = Get(key);
  return YamlMap(found ? *found : YAML::Node(), origin_, Qualified(key));
}

std::vector<YamlMap> YamlMap::MapList(const std::string& key) {
  const std::optional<YAML::Node> found = Get(key);
  std::vector<YamlMap> out;
  if (!found) return out;
  const YAML::Node& n = *found;
  if (!n.IsSequence()) Fail(key, "expected a list");
  for (std::size_t i = 0; i < n.size(); ++i)
    out.emplace_back(n[i], origin_, Qualified(key) + "[" + std::to_string(i) + "]");
  return out;
}

void YamlMap::Finish() const {
  if (!node_ || !node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (!used_.count(key)) throw InputError(Where(kv.first) + Qualified(key) + ": unknown key");
  }
}

}  // namespace diffloc
