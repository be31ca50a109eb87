// diffloc: ray casting against a mesh — the one place that talks to Embree.
//
// One RayCaster owns one Embree device and one committed scene (RAII; not copyable, movable).
// Queries are const and thread-safe. No Embree type appears in this header.
#pragma once

#include <array>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/mesh.h"

namespace diffloc {

// A ray origin + t·direction for t in [t_min, t_max]. The direction need not be unit length;
// the caster normalises it and measures t in metres.
struct Ray {
  Vec3 origin = Vec3::Zero();
  Vec3 direction = Vec3::UnitX();
  double t_min = 0.0;
  double t_max = std::numeric_limits<double>::infinity();
};

// The first surface a ray meets.
struct Hit {
  double distance = 0.0;  // metres from the ray origin
  int triangle = -1;      // index into Mesh::triangles
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::Zero();  // the mesh's face normal (as it was when the caster was built)
};

// The SIMD instruction set Embree is pinned to. Embree chooses its SIMD width at run time, and
// its BVH and traversal differ with it: the same rays hit in other last digits on SSE4.2, AVX2
// and AVX-512 machines, and the particle filter carries such digits into other results. Every
// x86-64 CPU since 2008 has SSE4.2; it costs a little tracing speed (docs/reproducibility.md).
inline constexpr const char* kEmbreeIsa = "sse4.2";

// The device configuration: "isa=" + kEmbreeIsa, or the environment's DIFFLOC_EMBREE_ISA (one of
// sse2, sse4.2, avx, avx2, avx512; "auto" lets Embree choose) for checking results across
// instruction sets. Throws InputError naming the variable for any other value.
std::string EmbreeDeviceConfig();

class RayCaster {
 public:
  // Builds the acceleration structure over `mesh` (robust, watertight traversal). The mesh is
  // copied into Embree's buffers; later changes to `mesh` are not seen. Throws std::runtime_error
  // if Embree reports an error.
  explicit RayCaster(const Mesh& mesh);
  ~RayCaster();
  RayCaster(RayCaster&&) noexcept;
  RayCaster& operator=(RayCaster&&) noexcept;
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  // Closest hit in [t_min, t_max], or nullopt. A ray with a non-finite or zero direction or a
  // non-finite origin never hits.
  std::optional<Hit> ClosestHit(const Ray& ray) const;

  // True when a surface lies strictly between `from` and `to` (both ends shrunk by `epsilon`
  // metres so that points on surfaces do not occlude themselves). Non-finite input: true.
  bool Occluded(const Vec3& from, const Vec3& to, double epsilon = 1e-6) const;

  // Batched forms (Embree's stream API): one result per ray, same order.
  std::vector<std::optional<Hit>> ClosestHits(std::span<const Ray> rays) const;
  // `segments[i]` = {from, to}; result[i] as Occluded(from, to, epsilon).
  std::vector<bool> OccludedBatch(std::span<const std::pair<Vec3, Vec3>> segments,
                                  double epsilon = 1e-6) const;

  std::size_t NumTriangles() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace diffloc
