#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <strata/mapping/map_range.hpp>
#include <strata/sim/ray_caster.hpp>
#include <string>

namespace strata::sim {
namespace {

// The intersect context of cast_all: Embree calls the filter for every candidate hit; recording it
// and rejecting it makes traversal go on to the end of the ray.
struct CollectContext {
  RTCIntersectContext base;  // first member: Embree passes a pointer to it
  std::vector<std::pair<float, std::pair<unsigned, unsigned>>>* hits;
};

void collect_hit(const RTCFilterFunctionNArguments* args) {
  if (args->valid[0] == 0) return;
  const auto* ctx = reinterpret_cast<const CollectContext*>(args->context);
  ctx->hits->push_back(
      {RTCRayN_tfar(args->ray, args->N, 0),
       {RTCHitN_geomID(args->hit, args->N, 0), RTCHitN_primID(args->hit, args->N, 0)}});
  args->valid[0] = 0;
}

}  // namespace

struct RayCaster::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<std::string> names;
  std::vector<TriangleMesh> meshes;  // kept for face normals with our winding
  Eigen::AlignedBox3d bounds;

  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }

  Eigen::Vector3f face_normal(unsigned geom, unsigned prim) const {
    const TriangleMesh& m = meshes[geom];
    const Eigen::Vector3i& t = m.triangles[prim];
    const Eigen::Vector3f n =
        (m.vertices[static_cast<std::size_t>(t[1])] - m.vertices[static_cast<std::size_t>(t[0])])
            .cross(m.vertices[static_cast<std::size_t>(t[2])] -
                   m.vertices[static_cast<std::size_t>(t[0])]);
    const float len = n.norm();
    return len > 0.0f ? Eigen::Vector3f(n / len) : Eigen::Vector3f::UnitZ();
  }
};

RayCaster::RayCaster(const World& world) : impl_(std::make_unique<Impl>()) {
  impl_->device = rtcNewDevice(nullptr);
  if (!impl_->device) throw std::runtime_error("RayCaster: Embree device creation failed");
  impl_->scene = rtcNewScene(impl_->device);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
  rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
  for (const WorldObject& o : world.objects) {
    const TriangleMesh& m = o.mesh;
    RTCGeometry g = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), m.vertices.size()));
    auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), m.triangles.size()));
    if (!v || !idx) {
      rtcReleaseGeometry(g);
      throw std::runtime_error("RayCaster: Embree buffer allocation failed for '" + o.name + "'");
    }
    for (std::size_t i = 0; i < m.vertices.size(); ++i) {
      std::memcpy(v + 3 * i, m.vertices[i].data(), 3 * sizeof(float));
      impl_->bounds.extend(m.vertices[i].cast<double>());
    }
    for (std::size_t i = 0; i < m.triangles.size(); ++i) {
      for (int k = 0; k < 3; ++k)
        idx[3 * i + static_cast<std::size_t>(k)] = static_cast<unsigned>(m.triangles[i][k]);
    }
    rtcCommitGeometry(g);
    rtcAttachGeometryByID(impl_->scene, g, static_cast<unsigned>(impl_->names.size()));
    rtcReleaseGeometry(g);
    impl_->names.push_back(o.name);
    impl_->meshes.push_back(m);
  }
  rtcCommitScene(impl_->scene);
  if (rtcGetDeviceError(impl_->device) != RTC_ERROR_NONE) {
    throw std::runtime_error("RayCaster: Embree failed to build the scene");
  }
}

RayCaster::~RayCaster() = default;
RayCaster::RayCaster(RayCaster&&) noexcept = default;
RayCaster& RayCaster::operator=(RayCaster&&) noexcept = default;

namespace {

// One Embree ray from o along d over [t_min, t_max], with no hit yet.
RTCRayHit single_ray(const Eigen::Vector3f& o, const Eigen::Vector3f& d, float t_min, float t_max) {
  RTCRayHit rh;
  rh.ray.org_x = o.x();
  rh.ray.org_y = o.y();
  rh.ray.org_z = o.z();
  rh.ray.dir_x = d.x();
  rh.ray.dir_y = d.y();
  rh.ray.dir_z = d.z();
  rh.ray.tnear = t_min;
  rh.ray.tfar = t_max;
  rh.ray.time = 0.0f;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  return rh;
}

// Embree asserts (and aborts) on a ray whose origin or direction exceeds about 1.8e18; far
// below that a float origin no longer resolves the world. A start of --at 1e20,0,0 aborted.
constexpr float kMaxOrigin = 1e9f;
void check_ray(const Eigen::Vector3f& o, const Eigen::Vector3f& d) {
  if (!(o.cwiseAbs().maxCoeff() <= kMaxOrigin) || !d.allFinite() || d.isZero()) {
    throw std::invalid_argument("RayCaster: a ray from " +
                                mapping::position_text(o.cast<double>()) +
                                " is not finite or starts beyond +-1e9 m");
  }
}

}  // namespace

std::optional<RayHit> RayCaster::cast(const Eigen::Vector3f& o, const Eigen::Vector3f& d,
                                      float t_min, float t_max) const {
  check_ray(o, d);
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh = single_ray(o, d, t_min, t_max);
  rtcIntersect1(impl_->scene, &ctx, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  return RayHit{rh.ray.tfar, impl_->face_normal(rh.hit.geomID, rh.hit.primID), rh.hit.geomID};
}

std::vector<RayHit> RayCaster::cast_all(const Eigen::Vector3f& o, const Eigen::Vector3f& d,
                                        float t_min, float t_max) const {
  check_ray(o, d);
  std::vector<std::pair<float, std::pair<unsigned, unsigned>>> raw;
  CollectContext ctx;
  rtcInitIntersectContext(&ctx.base);
  ctx.base.filter = collect_hit;
  ctx.hits = &raw;
  RTCRayHit rh = single_ray(o, d, t_min, t_max);
  rtcIntersect1(impl_->scene, &ctx.base, &rh);
  std::sort(raw.begin(), raw.end());
  raw.erase(std::unique(raw.begin(), raw.end()), raw.end());
  std::vector<RayHit> hits;
  hits.reserve(raw.size());
  for (const auto& [t, id] : raw)
    hits.push_back({t, impl_->face_normal(id.first, id.second), id.first});
  return hits;
}

void RayCaster::cast_fan(const Eigen::Vector3f& o, const Eigen::Vector3f* dirs, std::size_t n,
                         float t_min, float t_max, float* distances) const {
  if (n > 0) check_ray(o, dirs[0]);  // one origin; the directions are the caller's unit ones
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;  // one origin, neighbouring directions
  constexpr std::size_t kPacket = 8;
  alignas(32) RTCRayHit8 rh;
  alignas(32) int valid[kPacket];
  for (std::size_t start = 0; start < n; start += kPacket) {
    const std::size_t count = std::min(kPacket, n - start);
    for (std::size_t k = 0; k < kPacket; ++k) {
      const bool on = k < count;
      valid[k] = on ? -1 : 0;
      const Eigen::Vector3f& d = dirs[on ? start + k : start];
      rh.ray.org_x[k] = o.x();
      rh.ray.org_y[k] = o.y();
      rh.ray.org_z[k] = o.z();
      rh.ray.dir_x[k] = d.x();
      rh.ray.dir_y[k] = d.y();
      rh.ray.dir_z[k] = d.z();
      rh.ray.tnear[k] = t_min;
      rh.ray.tfar[k] = t_max;
      rh.ray.time[k] = 0.0f;
      rh.ray.mask[k] = 0xFFFFFFFFu;
      rh.ray.id[k] = static_cast<unsigned>(k);
      rh.ray.flags[k] = 0;
      rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
      rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
    }
    rtcIntersect8(valid, impl_->scene, &ctx, &rh);
    for (std::size_t k = 0; k < count; ++k) {
      distances[start + k] = rh.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID
                                 ? std::numeric_limits<float>::infinity()
                                 : rh.ray.tfar[k];
    }
  }
}

const std::string& RayCaster::object_name(unsigned object) const {
  if (object >= impl_->names.size()) {
    throw std::out_of_range("RayCaster::object_name: no object " + std::to_string(object));
  }
  return impl_->names[object];
}

const Eigen::AlignedBox3d& RayCaster::bounds() const { return impl_->bounds; }

}  // namespace strata::sim
