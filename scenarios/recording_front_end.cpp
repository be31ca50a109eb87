#include "scenarios/recording_front_end.h"

#include <yaml-cpp/yaml.h>

#include "core/error.h"
#include "scenarios/scenario.h"

namespace diffloc {
namespace {

// The settings with each override written into its `frontend:` section, as YAML text.
std::string WithOverrides(const std::string& settings, const std::string& origin,
                          const std::vector<std::string>& overrides) {
  YAML::Node root;
  try {
    root = settings.empty() ? YAML::Node(YAML::NodeType::Map) : YAML::Load(settings);
  } catch (const YAML::ParserException&) {
    return settings;  // ParseFrontEndSettings says where
  }
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) return settings;
  for (const std::string& o : overrides) {
    const std::size_t eq = o.find('=');
    std::string key = o.substr(0, eq);
    if (key.rfind("frontend.", 0) == 0) key = key.substr(9);
    if (eq == std::string::npos || key.empty() || eq + 1 >= o.size())
      throw InputError("--set " + o + ": expected KEY=VALUE, e.g. srp.min_frequency_hz=300");
    YAML::Node value;
    try {
      value = YAML::Load(o.substr(eq + 1));
    } catch (const YAML::ParserException& e) {
      throw InputError("--set " + o + ": the value is not valid YAML: " + e.msg);
    }
    if (!root["frontend"] || root["frontend"].IsNull())
      root["frontend"] = YAML::Node(YAML::NodeType::Map);
    if (root["frontend"].IsScalar()) {
      const std::string kind = root["frontend"].as<std::string>();
      root["frontend"] = YAML::Node(YAML::NodeType::Map);
      root["frontend"]["kind"] = kind;
    }
    // Walk the dotted key, creating mappings on the way.
    std::vector<YAML::Node> path{root["frontend"]};
    std::size_t start = 0;
    for (std::size_t dot; (dot = key.find('.', start)) != std::string::npos; start = dot + 1) {
      YAML::Node next = path.back()[key.substr(start, dot - start)];
      if (next && next.IsDefined() && !next.IsMap() && !next.IsNull())
        throw InputError("--set " + o + ": " + origin + " holds a value at " + key.substr(0, dot) +
                         ", not a section");
      if (!next || !next.IsMap())
        path.back()[key.substr(start, dot - start)] = YAML::Node(YAML::NodeType::Map);
      path.push_back(path.back()[key.substr(start, dot - start)]);
    }
    path.back()[key.substr(start)] = value;
  }
  YAML::Emitter out;
  out << root;
  return out.c_str();
}

}  // namespace

RecordingFrontEnd ResolveRecordingFrontEnd(const std::string& settings, const std::string& origin,
                                           const std::vector<std::string>& overrides,
                                           const std::optional<std::string>& kind,
                                           double temperature_c) {
  const auto parse = [&](const std::string& text, const std::string& where) {
    Scenario s;
    s.file = where.empty() ? "the front end" : where;  // names it in the derived fields' errors
    s.frontend = kind.value_or("srp-phat");
    s.simulation.temperature_c = temperature_c;
    ParseFrontEndSettings(text, where, &s);
    return s;
  };
  // The file alone first, so that its own mistakes are reported at its own lines; then with the
  // overrides, whose mistakes name the override's key.
  Scenario s = parse(settings, origin);
  std::string text = settings;
  std::string where = origin;
  if (!overrides.empty()) {
    text = WithOverrides(settings, origin, overrides);
    where = (origin.empty() ? "" : origin + " with ") + "--set";
    s = parse(text, where);
  }
  if (where.empty()) where = "the front end";
  if (kind && s.frontend != *kind)
    throw InputError(where + ": frontend.kind: " + s.frontend + ", but the command line asks for " +
                     *kind);
  const FrontEndType* type = FindFrontEndType(s.frontend);
  if (type == nullptr || type->input != FrontEndInput::kAudio)
    throw InputError(where + ": frontend.kind: " + s.frontend + " does not hear audio (" +
                     FrontEndNames(FrontEndInput::kAudio) + ")");
  RecordingFrontEnd out;
  out.kind = s.frontend;
  out.context = s.MakeFrontEndContext({SignalClass{}});
  const YAML::Node root = text.empty() ? YAML::Node() : YAML::Load(text);
  out.array_given = root && root.IsMap() && root["frontend"] && root["frontend"].IsMap() &&
                    root["frontend"]["array"].IsDefined();
  return out;
}

}  // namespace diffloc
