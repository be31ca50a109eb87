// diffloc: the scenario YAML's plain keys, one table per struct (internal to scenarios/).
//
// Each row names a key as the YAML writes it and the member it fills. The reader and the writer
// of scenario YAML both walk these tables, so a key exists in both or in neither; keys that are
// not plain numbers or flags (tracks, rooms, files, choices) are read and written by hand in
// scenario_yaml.cpp.
#pragma once

#include <yaml-cpp/yaml.h>

#include <type_traits>
#include <variant>
#include <vector>

#include "scenarios/scenario.h"
#include "scenarios/yaml_reader.h"

namespace diffloc {

template <class T>
struct KeyField {
  const char* key;
  std::variant<double T::*, int T::*, bool T::*> member;
  const char* meaning;  // one line, with its unit, for `diffloc keys`
};

template <class T>
using KeyTable = std::vector<KeyField<T>>;

// Reads every key of `table` present in `map` into *out (absent keys keep *out's values).
template <class T>
void ReadKeys(YamlMap& map, const KeyTable<T>& table, T* out) {
  for (const KeyField<T>& f : table)
    std::visit(
        [&](auto member) {
          auto& value = out->*member;
          using V = std::remove_reference_t<decltype(value)>;
          if constexpr (std::is_same_v<V, double>) value = map.Number(f.key, value);
          if constexpr (std::is_same_v<V, int>) value = map.Integer(f.key, value);
          if constexpr (std::is_same_v<V, bool>) value = map.Boolean(f.key, value);
        },
        f.member);
}

// Writes every key of `table` with its value in `v` (inside an open YAML map).
template <class T>
void WriteKeys(YAML::Emitter& out, const KeyTable<T>& table, const T& v) {
  for (const KeyField<T>& f : table)
    std::visit([&](auto member) { out << YAML::Key << f.key << YAML::Value << v.*member; },
               f.member);
}

// source.activity
const KeyTable<ActivityOptions>& ActivityKeys();
// localizer_mesh (besides reconstructed and seed)
const KeyTable<ReconstructionOptions>& ReconstructionKeys();
// simulation
const KeyTable<SimulationSpec>& SimulationKeys();
// frontend: the keys both kinds share, and those of kind: geometric only
const KeyTable<FrontEndCommon>& SharedFrontEndKeys();
const KeyTable<GeometricFrontEndOptions>& GeometricFrontEndKeys();
// frontend.audio (besides snr_db), frontend.srp, frontend.onset
const KeyTable<ImpulseResponseOptions>& AudioKeys();
const KeyTable<SrpPhatOptions>& SrpKeys();
const KeyTable<OnsetOptions>& OnsetKeys();

}  // namespace diffloc
