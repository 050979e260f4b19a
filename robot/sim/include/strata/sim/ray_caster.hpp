#pragma once
/// @file Ray casting against a world: one Embree scene of all its triangles.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <memory>
#include <optional>
#include <strata/sim/world.hpp>
#include <string>
#include <vector>

namespace strata::sim {

struct RayHit {
  float distance = 0.0f;                              ///< Along the unit direction [m].
  Eigen::Vector3f normal = Eigen::Vector3f::UnitZ();  ///< Unit face normal (outward), world.
  unsigned object = 0;                                ///< Index into World::objects.

  /// The ray met the face from behind: its origin is inside a solid (or under a plane).
  bool from_inside(const Eigen::Vector3f& dir) const { return normal.dot(dir) > 0.0f; }
};

/// An Embree scene built once from a world; immutable afterwards, so every cast is thread-safe.
/// Move-only.
class RayCaster {
 public:
  /// @throws std::runtime_error when Embree cannot build the scene.
  explicit RayCaster(const World& world);
  ~RayCaster();
  RayCaster(RayCaster&&) noexcept;
  RayCaster& operator=(RayCaster&&) noexcept;

  /// First surface along the unit direction `dir` from `origin` with distance in
  /// [t_min, t_max] [m], or nullopt. Every cast throws std::invalid_argument for an origin
  /// beyond +-1e9 m or not finite, or a zero or non-finite direction (Embree would abort).
  std::optional<RayHit> cast(const Eigen::Vector3f& origin, const Eigen::Vector3f& dir, float t_min,
                             float t_max) const;

  /// Every surface along the ray with distance in [t_min, t_max], nearest first, coincident
  /// faces included (where two solids touch, both faces are reported).
  std::vector<RayHit> cast_all(const Eigen::Vector3f& origin, const Eigen::Vector3f& dir,
                               float t_min, float t_max) const;

  /// Distances along `n` unit directions from one origin (a laser line) into `distances`
  /// [m]; +inf where nothing lies within [t_min, t_max]. Casts in packets of 8.
  void cast_fan(const Eigen::Vector3f& origin, const Eigen::Vector3f* dirs, std::size_t n,
                float t_min, float t_max, float* distances) const;

  /// Name of a world object ("model::link::collision").
  const std::string& object_name(unsigned object) const;
  /// Bounding box of all geometry.
  const Eigen::AlignedBox3d& bounds() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace strata::sim
