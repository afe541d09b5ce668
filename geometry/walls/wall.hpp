#pragma once
// A rigid wall that bounds the fluid (paper Sec. 2.2-3.5, the *DEFINE_FP_TO_SURFACE_COUPLING
// surfaces). Every wall answers the same questions about a point x: how far it is from the
// wall surface, signed so that the FLUID side is positive; which point of the surface is
// closest; and the unit normal n_w of the surface at that point, pointing INTO the fluid.
// The boundary conditions (free or no slip, contact angle) are applied along n_w, and
// WallSet::project_out uses it so that no particle crosses a wall.
#include <string>
#include <utility>
#include <vector>

#include "framework/core/types.hpp"
#include "framework/parallel/bounding_box.hpp"

namespace ispg {

/// Everything a wall knows about one point, computed in one pass (the three accessors of
/// Wall share most of their work).
struct WallPointQuery {
  double signed_distance;  ///< > 0 on the fluid side, < 0 behind the wall, 0 on it
  Vec3 closest_point;      ///< the nearest point of the wall surface
  Vec3 normal;             ///< unit n_w at closest_point, pointing into the fluid
};

/// A plane piece of a wall surface: a point on it and its unit normal into the fluid.
struct WallPlane {
  Vec3 point;
  Vec3 normal;

  /// The mirror image of x across the plane.
  Vec3 reflect(const Vec3& x) const { return x - 2 * (x - point).dot(normal) * normal; }
};

class Wall {
 public:
  explicit Wall(std::string name) : name_(std::move(name)) {}
  virtual ~Wall() = default;
  Wall(const Wall&) = delete;
  Wall& operator=(const Wall&) = delete;

  /// The user's name of the wall (the key of its case-file section).
  const std::string& name() const { return name_; }

  /// Distance, closest point and normal for x (see WallPointQuery).
  virtual WallPointQuery query(const Vec3& x) const = 0;

  /// Axis-aligned box that holds the whole wall surface; unbounded axes are +-infinity
  /// (a plane), so a caller can cull walls that are far from a region.
  virtual BoundingBox bounding_box() const = 0;

  /// The pieces of the wall surface that lie nearer than `reach` to x, as planes appended
  /// to `planes`: the nearest piece only, unless a wall has several faces that meet near x
  /// (a box's edges and corners), which then all count. Exact for plane faces, first order
  /// for a curved surface (the default: the tangent plane at the closest point). Their
  /// normals are the faces the wall conditions act along; mirror images are reflected
  /// across them.
  virtual void near_planes(const Vec3& x, double reach, std::vector<WallPlane>& planes) const {
    const WallPointQuery q = query(x);
    if (q.signed_distance < reach) planes.push_back({q.closest_point, q.normal});
  }

  /// The projector onto the directions along which translating the wall leaves it the
  /// same (I - n n^T for a plane; zero for a bounded wall, the default). Along them a wall
  /// with free slip exerts no force on the fluid.
  virtual Mat3 invariant_translations() const { return Mat3::Zero(); }
  /// The projector onto the directions a of the axes such that a rotation about any line
  /// along a leaves the wall the same (n n^T for a plane; zero by default). About such an
  /// axis a wall with free slip exerts no torque on the fluid: its forces are along n.
  virtual Mat3 invariant_rotation_axes() const { return Mat3::Zero(); }

  double signed_distance(const Vec3& x) const { return query(x).signed_distance; }
  Vec3 closest_point(const Vec3& x) const { return query(x).closest_point; }
  /// n_w: the unit normal of the wall surface at the closest point, pointing into the fluid.
  Vec3 normal(const Vec3& x) const { return query(x).normal; }

 private:
  std::string name_;
};

}  // namespace ispg
