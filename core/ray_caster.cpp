#include "core/ray_caster.h"

#include <embree3/rtcore.h>

#include "core/error.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iterator>
#include <limits>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>

namespace diffloc {

struct RayCaster::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<Vec3> vertices;  // for exact hit points
  std::vector<std::array<int, 3>> triangles;
  std::vector<Vec3> normals;
  // For a two-sided surface (coincident triangles of opposite winding) the twin of each
  // triangle, else -1: a hit reports the side that faces the ray.
  std::vector<int> twin;
  std::mutex error_mutex;
  std::string error;  // first error Embree reported

  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }

  static void OnError(void* user, RTCError code, const char* message) {
    auto* self = static_cast<Impl*>(user);
    std::lock_guard<std::mutex> lock(self->error_mutex);
    if (self->error.empty())
      self->error = "Embree error " + std::to_string(static_cast<int>(code)) + ": " +
                    (message ? message : "");
  }

  void ThrowIfError() {
    std::lock_guard<std::mutex> lock(error_mutex);
    if (!error.empty()) throw std::runtime_error(error);
  }
};

namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

// Fills an Embree ray; returns false when the ray is not valid (non-finite, zero direction, empty
// interval): such a ray is never sent to Embree.
bool ToEmbree(const Ray& ray, RTCRay* out, double* dir_norm) {
  const double len = ray.direction.norm();
  // Embree's rays are single precision and it asserts on absurd ones: an origin beyond 10⁸ m is
  // treated like a non-finite one (no hit, never sent).
  constexpr double kMaxOrigin = 1e8;
  if (!ray.origin.allFinite() || !ray.direction.allFinite() || !(len > 0) ||
      std::isnan(ray.t_min) || std::isnan(ray.t_max) || !(ray.t_max > ray.t_min) ||
      ray.origin.cwiseAbs().maxCoeff() > kMaxOrigin) {
    return false;
  }
  const Vec3 d = ray.direction / len;
  out->org_x = static_cast<float>(ray.origin.x());
  out->org_y = static_cast<float>(ray.origin.y());
  out->org_z = static_cast<float>(ray.origin.z());
  out->dir_x = static_cast<float>(d.x());
  out->dir_y = static_cast<float>(d.y());
  out->dir_z = static_cast<float>(d.z());
  out->tnear = static_cast<float>(std::max(0.0, ray.t_min));
  out->tfar = std::isinf(ray.t_max) ? kInfinity : static_cast<float>(ray.t_max);
  out->time = 0.0f;
  out->mask = 0xFFFFFFFFu;
  out->id = 0;
  out->flags = 0;
  *dir_norm = len;
  return true;
}

void InitHit(RTCHit* hit) {
  hit->geomID = RTC_INVALID_GEOMETRY_ID;
  hit->primID = RTC_INVALID_GEOMETRY_ID;
  for (unsigned& id : hit->instID) id = RTC_INVALID_GEOMETRY_ID;
}

bool SegmentRay(const Vec3& from, const Vec3& to, double epsilon, RTCRay* out) {
  const Vec3 d = to - from;
  const double len = d.norm();
  if (!from.allFinite() || !to.allFinite()) return false;
  Ray ray{from, d, epsilon, len - epsilon};
  double unused;
  if (!(len > 2 * epsilon)) {  // too short to hold anything: cast a zero-length probe
    return false;
  }
  return ToEmbree(ray, out, &unused);
}

}  // namespace

std::string EmbreeDeviceConfig() {
  const char* isa = std::getenv("DIFFLOC_EMBREE_ISA");
  const std::string chosen = isa ? isa : kEmbreeIsa;
  static const char* const kKnown[] = {"sse2", "sse4.2", "avx", "avx2", "avx512"};
  if (chosen == "auto") return "";
  if (std::find(std::begin(kKnown), std::end(kKnown), chosen) == std::end(kKnown))
    throw InputError("DIFFLOC_EMBREE_ISA = '" + chosen +
                     "': expected one of auto, sse2, sse4.2, avx, avx2, avx512");
  return "isa=" + chosen;
}

RayCaster::RayCaster(const Mesh& mesh) : impl_(std::make_unique<Impl>()) {
  impl_->vertices = mesh.vertices;
  impl_->triangles = mesh.triangles;
  impl_->normals = mesh.normals;
  impl_->twin.assign(mesh.triangles.size(), -1);
  {
    std::map<std::array<int, 3>, int> by_vertices;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      std::array<int, 3> key = mesh.triangles[t];
      std::sort(key.begin(), key.end());
      auto [it, inserted] = by_vertices.try_emplace(key, static_cast<int>(t));
      if (!inserted) {
        impl_->twin[t] = it->second;
        impl_->twin[it->second] = static_cast<int>(t);
      }
    }
  }
  impl_->device = rtcNewDevice(EmbreeDeviceConfig().c_str());
  if (!impl_->device)
    throw std::runtime_error("Embree: cannot create a device with '" + EmbreeDeviceConfig() +
                             "' (does this CPU have SSE4.2? DIFFLOC_EMBREE_ISA=auto lets Embree "
                             "choose)");
  rtcSetDeviceErrorFunction(impl_->device, &Impl::OnError, impl_.get());

  impl_->scene = rtcNewScene(impl_->device);
  // Robust mode: watertight traversal, no precision-reducing shortcuts.
  rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
  if (!mesh.triangles.empty()) {
    RTCGeometry geometry = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0,
                                                           RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                           mesh.vertices.size()));
    auto* ib = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                3 * sizeof(unsigned), mesh.triangles.size()));
    impl_->ThrowIfError();
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
      for (int k = 0; k < 3; ++k) vb[3 * i + k] = static_cast<float>(mesh.vertices[i][k]);
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
      for (int k = 0; k < 3; ++k) ib[3 * t + k] = static_cast<unsigned>(mesh.triangles[t][k]);
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(impl_->scene, geometry);
    rtcReleaseGeometry(geometry);
  }
  rtcCommitScene(impl_->scene);
  impl_->ThrowIfError();
}

RayCaster::~RayCaster() = default;
RayCaster::RayCaster(RayCaster&&) noexcept = default;
RayCaster& RayCaster::operator=(RayCaster&&) noexcept = default;

std::size_t RayCaster::NumTriangles() const { return impl_->triangles.size(); }

namespace {

// The distance along the unit direction d from o to the plane of triangle t, in double precision;
// `fallback` (Embree's single-precision distance) for a ray that grazes the plane. Embree's
// distance is a float computed with the CPU's approximate reciprocal (rcpps), whose last bits
// differ between CPUs: recomputing it keeps a hit's distance and point the same on any machine
// (docs/reproducibility.md) and exact to double precision.
double PlaneDistance(const Vec3& o, const Vec3& d, const std::array<int, 3>& t,
                     const std::vector<Vec3>& vertices, double fallback) {
  const Vec3& a = vertices[t[0]];
  const Vec3 n = (vertices[t[1]] - a).cross(vertices[t[2]] - a);
  const double n_dot_d = n.dot(d);
  const double distance = n.dot(a - o) / n_dot_d;
  // Accept the exact value only where it agrees with Embree's to well within a float's error
  // over the scene: a grazing ray's plane distance is ill-conditioned.
  if (!std::isfinite(distance) || std::abs(distance - fallback) > 1e-3 * (1.0 + fallback))
    return fallback;
  return distance;
}

// A batch's placeholder for a ray not to cast: an empty interval, which Embree skips.
RTCRay SkippedRay() {
  RTCRay ray{};
  ray.tnear = 1.0f;
  ray.tfar = 0.0f;
  ray.dir_x = 1.0f;
  ray.mask = 0xFFFFFFFFu;
  return ray;
}

// The context of a batch of rays in many directions.
RTCIntersectContext IncoherentContext() {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
  return context;
}

// The mesh as the caster keeps it beside Embree's copy.
struct SceneArrays {
  const std::vector<Vec3>& vertices;
  const std::vector<std::array<int, 3>>& triangles;
  const std::vector<Vec3>& normals;
  const std::vector<int>& twin;
};

std::optional<Hit> FromEmbree(const RTCRayHit& rh, const Ray& ray, double dir_norm,
                              const SceneArrays& scene) {
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  const std::vector<Vec3>& normals = scene.normals;
  const std::vector<int>& twin = scene.twin;
  Hit hit;
  hit.triangle = static_cast<int>(rh.hit.primID);
  const Vec3 d = ray.direction / dir_norm;
  hit.distance =
      PlaneDistance(ray.origin, d, scene.triangles[hit.triangle], scene.vertices, rh.ray.tfar);
  if (twin[hit.triangle] >= 0 && normals[hit.triangle].dot(d) > 0)
    hit.triangle = twin[hit.triangle];
  hit.point = ray.origin + d * hit.distance;
  hit.normal = normals[hit.triangle];
  return hit;
}

}  // namespace

std::optional<Hit> RayCaster::ClosestHit(const Ray& ray) const {
  RTCRayHit rh;
  double dir_norm = 1.0;
  if (!ToEmbree(ray, &rh.ray, &dir_norm)) return std::nullopt;
  InitHit(&rh.hit);
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  rtcIntersect1(impl_->scene, &context, &rh);
  return FromEmbree(rh, ray, dir_norm,
                    {impl_->vertices, impl_->triangles, impl_->normals, impl_->twin});
}

bool RayCaster::Occluded(const Vec3& from, const Vec3& to, double epsilon) const {
  if (!from.allFinite() || !to.allFinite()) return true;
  RTCRay ray;
  if (!SegmentRay(from, to, epsilon, &ray)) return false;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  rtcOccluded1(impl_->scene, &context, &ray);
  return ray.tfar == -kInfinity;
}

std::vector<std::optional<Hit>> RayCaster::ClosestHits(std::span<const Ray> rays) const {
  std::vector<RTCRayHit> batch(rays.size());
  std::vector<double> norms(rays.size(), 1.0);
  std::vector<char> valid(rays.size(), 0);
  for (std::size_t i = 0; i < rays.size(); ++i) {
    valid[i] = ToEmbree(rays[i], &batch[i].ray, &norms[i]);
    InitHit(&batch[i].hit);
    if (!valid[i]) batch[i].ray = SkippedRay();
  }
  RTCIntersectContext context = IncoherentContext();
  if (!batch.empty())
    rtcIntersect1M(impl_->scene, &context, batch.data(), static_cast<unsigned>(batch.size()),
                   sizeof(RTCRayHit));
  std::vector<std::optional<Hit>> out(rays.size());
  for (std::size_t i = 0; i < rays.size(); ++i)
    if (valid[i])
      out[i] = FromEmbree(batch[i], rays[i], norms[i],
                          {impl_->vertices, impl_->triangles, impl_->normals, impl_->twin});
  return out;
}

std::vector<bool> RayCaster::OccludedBatch(std::span<const std::pair<Vec3, Vec3>> segments,
                                           double epsilon) const {
  std::vector<RTCRay> batch(segments.size());
  std::vector<bool> out(segments.size(), false);
  std::vector<char> cast(segments.size(), 0);
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const auto& [from, to] = segments[i];
    if (!from.allFinite() || !to.allFinite()) {
      out[i] = true;
    } else {
      cast[i] = SegmentRay(from, to, epsilon, &batch[i]);
    }
    if (!cast[i]) batch[i] = SkippedRay();
  }
  RTCIntersectContext context = IncoherentContext();
  if (!batch.empty())
    rtcOccluded1M(impl_->scene, &context, batch.data(), static_cast<unsigned>(batch.size()),
                  sizeof(RTCRay));
  for (std::size_t i = 0; i < segments.size(); ++i)
    if (cast[i]) out[i] = batch[i].tfar == -kInfinity;
  return out;
}

}  // namespace diffloc
