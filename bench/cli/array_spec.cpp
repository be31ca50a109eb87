#include "bench/cli/array_spec.h"

#include <yaml-cpp/yaml.h>

#include "core/error.h"
#include "core/text_file.h"
#include "scenarios/yaml_reader.h"

namespace diffloc {

MicArray ArrayFromCommandLine(const std::string& array, const std::string& mics_file) {
  if (array.empty() == mics_file.empty())
    throw InputError("give exactly one of --array cube[:SIDE] and --mics FILE.yaml");
  MicArray out;
  std::string why;
  if (!array.empty()) {
    double side = 0.3;
    if (array != "cube") {
      if (array.rfind("cube:", 0) != 0)
        throw InputError("--array " + array + ": expected cube or cube:SIDE");
      try {
        std::size_t used = 0;
        side = std::stod(array.substr(5), &used);
        if (used != array.size() - 5) throw std::invalid_argument("trailing text");
      } catch (const std::exception&) {
        throw InputError("--array " + array + ": SIDE must be a number of metres");
      }
      if (!(side >= 0.02 && side <= 5))
        throw InputError("--array " + array + ": SIDE must be in [0.02, 5] m");
    }
    return MicArray::Cube(side);
  }
  const std::string text = ReadTextFile(mics_file);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(mics_file + ":" + std::to_string(e.mark.line + 1) +
                     ": not valid YAML: " + e.msg);
  }
  if (!root.IsMap()) throw InputError(mics_file + ": expected a mapping with 'microphones'");
  YamlMap m(root, mics_file, "");
  m.Require(m.Has("microphones"), "microphones", "is required");
  out.positions = m.Vector3List("microphones");
  m.Require(out.IsValid(&why), "microphones", why);
  m.Finish();
  return out;
}

}  // namespace diffloc
