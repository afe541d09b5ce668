#pragma once
// All walls of a case with their properties, and the queries that involve several walls:
// the nearest wall of a point, and pushing a point back to a minimum distance from every
// wall (used so that no particle ever crosses a wall).
#include <cstddef>
#include <memory>
#include <vector>

#include "geometry/walls/wall.hpp"
#include "geometry/walls/wall_properties.hpp"

namespace ispg {

struct NearestWall {
  /// Index of the wall in the set; WallSet::npos when the set is empty.
  std::size_t index;
  /// Its signed distance (+infinity when the set is empty).
  double signed_distance;
};

class WallSet {
 public:
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);

  /// Adds a wall. Throws ispg::InputError if properties.name differs from wall->name(),
  /// if the name is already taken, or if the properties are invalid.
  void add(std::unique_ptr<const Wall> wall, WallProperties properties);

  std::size_t size() const { return walls_.size(); }
  bool empty() const { return walls_.empty(); }
  const Wall& wall(std::size_t i) const { return *walls_[i]; }
  const WallProperties& properties(std::size_t i) const { return properties_[i]; }
  /// Index of the wall with this name, or npos.
  std::size_t find(const std::string& name) const;

  /// The wall with the smallest signed distance to x. For a point in the fluid that is the
  /// nearest wall; a wall the point is behind (negative distance) wins over walls it is
  /// merely near, since that is the one to act on. Ties go to the wall added first.
  NearestWall nearest(const Vec3& x) const;

  /// Returns x moved so that it is on the fluid side of every wall at a distance of at
  /// least min_distance (>= 0). A point that already satisfies this for every wall is
  /// returned unchanged. Otherwise the walls are visited in turn, and a point closer than
  /// min_distance to a wall (or behind it) is moved to closest + min_distance * n_w, i.e.
  /// back to min_distance along that wall's normal; passes repeat until a pass moves
  /// nothing, because fixing one wall can spoil another near edges and corners (box
  /// corners need up to three passes, walls meeting at acute angles a few more).
  /// Throws ispg::Error naming the point and the walls if max_passes() passes do not
  /// settle it, which happens when the free space is narrower than 2 * min_distance, or
  /// when a point deep inside an obstacle that rests on another wall is pushed back and
  /// forth between the two.
  Vec3 project_out(const Vec3& x, double min_distance) const;

  /// The projector onto the directions in which no wall exerts a force on the fluid: those
  /// along which every wall is invariant (Wall::invariant_translations), when every wall has
  /// free slip; zero otherwise (and the identity for an empty set). The fluid's total
  /// momentum along them is conserved.
  Mat3 free_slip_translations() const;
  /// The same for rotations: the projector onto the axis directions about which every wall
  /// is invariant (Wall::invariant_rotation_axes) when every wall has free slip (the normal
  /// of parallel planes), zero otherwise, the identity for an empty set. The fluid's angular
  /// momentum about such an axis through any point is conserved.
  Mat3 free_slip_rotation_axes() const;

  /// Appends to `points` the mirror image of each of its first `count` points across every
  /// wall face nearer than `reach` to it (Wall::near_planes) and not nearer than `closest`.
  /// Among them, the Voronoi cell of a point on the fluid side is its cell among the points
  /// alone, cut off at those faces: a point behind a face is nearer to the image of a source
  /// than to the source, and a point on the fluid side is never nearer to an image than to
  /// its source. A point nearer than `closest` to a face (a node on the wall) has no image,
  /// which would coincide with it, and its own cell is not one cut at the face.
  void append_mirror_images(std::vector<Vec3>& points, std::size_t count, double reach, double closest) const;

  int max_passes() const { return max_passes_; }
  void set_max_passes(int passes);

 private:
  /// The intersection of the walls' subspaces `invariant` (free_slip_translations says how).
  Mat3 free_slip_subspace(Mat3 (Wall::*invariant)() const) const;

  std::vector<std::unique_ptr<const Wall>> walls_;
  std::vector<WallProperties> properties_;
  int max_passes_ = 64;
};

}  // namespace ispg
