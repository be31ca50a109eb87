// diffloc: strict reading of one YAML mapping — every key known, every value checked, errors
// with file, line and key (internal to scenarios/).
#pragma once

#include <yaml-cpp/yaml.h>

#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/mesh.h"

namespace diffloc {

class YamlMap {
 public:
  // `path` is the dotted key of this mapping ("" at the top), `origin` the file name.
  YamlMap(const YAML::Node& node, std::string origin, std::string path);

  bool Has(const std::string& key) const;
  // True when the key is present and holds a plain value (not a mapping or list).
  bool IsScalar(const std::string& key) const;
  double Number(const std::string& key, double fallback);
  int Integer(const std::string& key, int fallback);
  std::uint64_t Unsigned(const std::string& key, std::uint64_t fallback);
  bool Boolean(const std::string& key, bool fallback);
  std::string String(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& allowed = {});
  Vec3 Vector3(const std::string& key, const Vec3& fallback);
  Eigen::Vector2d Vector2(const std::string& key, const Eigen::Vector2d& fallback);
  std::vector<Vec3> Vector3List(const std::string& key);
  std::vector<std::vector<double>> NumberRows(const std::string& key, std::size_t width);
  YamlMap Map(const std::string& key);  // an empty map when absent
  std::vector<YamlMap> MapList(const std::string& key);

  // Throws for any key that was never asked for (an unknown key).
  void Finish() const;
  // An error at this mapping's key (or at the mapping itself when key is empty).
  [[noreturn]] void Fail(const std::string& key, const std::string& what) const;
  // Checks `ok` or fails at key with `what`.
  void Require(bool ok, const std::string& key, const std::string& what) const {
    if (!ok) Fail(key, what);
  }

 private:
  std::optional<YAML::Node> Get(const std::string& key);
  std::string Where(const YAML::Node& node) const;
  std::string Qualified(const std::string& key) const;
  double ToNumber(const YAML::Node& node, const std::string& key) const;

  YAML::Node node_;
  std::string origin_;
  std::string path_;
  std::set<std::string> used_;
};

}  // namespace diffloc
