#include "core/materials.h"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace diffloc {

BandArray Material::ReflectionFactor() const {
  BandArray r;
  for (int b = 0; b < kNumBands; ++b) r[b] = std::sqrt(std::max(0.0, 1.0 - absorption[b]));
  return r;
}

const std::vector<Material>& MaterialTable() {
  // Random-incidence absorption coefficients, 125 Hz – 4 kHz, from the standard tables in
  // F. A. Everest & K. C. Pohlmann, "Master Handbook of Acoustics" (appendix of absorption
  // coefficients) and M. Vorländer, "Auralization" (2008), Table A.1, rounded. Those tables
  // stop at 125 Hz and 4 kHz: the 63 Hz band repeats the 125 Hz value and the 8 kHz band the
  // 4 kHz value (materials change slowly outside that range; air absorption is not modelled).
  //                              63     125    250    500    1k     2k     4k     8k
  static const std::vector<Material> kTable = {
      {"concrete", {0.01, 0.01, 0.01, 0.015, 0.02, 0.02, 0.02, 0.02}},   // floor, sealed
      {"plaster", {0.013, 0.013, 0.015, 0.02, 0.03, 0.04, 0.05, 0.05}},  // gypsum on masonry
      {"wood", {0.15, 0.15, 0.11, 0.10, 0.07, 0.06, 0.07, 0.07}},        // wooden floor/panels
      {"carpet", {0.02, 0.02, 0.06, 0.14, 0.37, 0.60, 0.65, 0.65}},      // heavy, on concrete
      {"glass", {0.35, 0.35, 0.25, 0.18, 0.12, 0.07, 0.04, 0.04}},       // ordinary window
      {"furniture", {0.28, 0.28, 0.22, 0.17, 0.09, 0.10, 0.11, 0.11}},   // plywood cabinet
      // A suspended acoustic ceiling tile: G. Ballou (ed.), "Audio Engineering: Know It All"
      // (Newnes 2009), Table 29.3, "wood fibre ceiling tile" — α 0.4–0.8 from 250 Hz up, as
      // the mineral-fibre tiles of most labs and offices.
      {"ceiling_tile", {0.15, 0.15, 0.40, 0.70, 0.80, 0.80, 0.80, 0.80}},
      {"rigid", {0, 0, 0, 0, 0, 0, 0, 0}},  // ideal, for tests
  };
  return kTable;
}

const Material* FindMaterial(const std::string& name) {
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const Material& m : MaterialTable())
    if (m.name == lower) return &m;
  return nullptr;
}

std::vector<std::string> ReplaceUnknownMaterials(std::vector<std::string>* material_names,
                                                 const std::string& fallback) {
  std::vector<std::string> replaced;
  for (std::string& name : *material_names)
    if (!FindMaterial(name)) {
      if (std::find(replaced.begin(), replaced.end(), name) == replaced.end())
        replaced.push_back(name);
      name = fallback;
    }
  return replaced;
}

}  // namespace diffloc
