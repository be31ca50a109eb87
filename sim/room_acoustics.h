// diffloc: statistical room acoustics — volume, absorption and Eyring's reverberation time,
// which set the diffuse late tail of the signal-level front end (DESIGN §6.4).
#pragma once

#include "core/mesh.h"
#include "core/bands.h"

namespace diffloc {

struct RoomAcoustics {
  double volume_m3 = 0;             // the air's volume
  double surface_m2 = 0;            // every surface the air touches (both faces of a thin screen)
  BandArray mean_absorption{};      // area-weighted α_b
  BandArray t60_s{};                // Eyring's reverberation time per band
  bool volume_from_bounds = false;  // the mesh is not closed: volume of its bounding box
};

// Eyring's reverberation time T60 = 24 ln(10) V / (−c S ln(1 − ᾱ)) (seconds); air absorption
// is left out, as it is in the path gains. ᾱ must be in [0, 1); returns +inf for ᾱ = 0.
double EyringT60(double volume_m3, double surface_m2, double mean_absorption,
                 double speed_of_sound);

// The room's acoustics from its mesh (normals into the air, DESIGN §4) and the material table.
// The air's volume is −Σ_t det(v0, v1, v2)/6 over triangles whose normals face the air, which
// holds for a closed room with closed obstacles in it; when that is not positive (an open scan)
// the bounding box's volume is used and `volume_from_bounds` says so. Throws InputError for a
// material that is not in the table.
RoomAcoustics ComputeRoomAcoustics(const Mesh& mesh, double speed_of_sound);

}  // namespace diffloc
