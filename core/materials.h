// diffloc: surface materials with 8-band absorption coefficients (DESIGN §6.2).
#pragma once

#include <string>
#include <vector>

#include "core/bands.h"

namespace diffloc {

struct Material {
  std::string name;
  BandArray absorption{};  // α_b per octave band (63 Hz … 8 kHz), random incidence

  // Pressure reflection factor √(1 − α_b) per band.
  BandArray ReflectionFactor() const;
};

// The built-in table: concrete, plaster, wood, carpet, glass, furniture, ceiling_tile, and
// "rigid" (α = 0).
const std::vector<Material>& MaterialTable();

// The material of that name, or nullptr. Lookup ignores case.
const Material* FindMaterial(const std::string& name);

// Replaces every name in `material_names` that is not in the table by `fallback` (which must be)
// and returns the names replaced, each once, in order. Scans and most exports name no material
// of ours (assimp calls an OBJ's without .mtl "DefaultMaterial").
std::vector<std::string> ReplaceUnknownMaterials(std::vector<std::string>* material_names,
                                                 const std::string& fallback);

}  // namespace diffloc
