#include "geometry/walls/wall_set.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <limits>
#include <sstream>

#include "framework/core/error.hpp"

namespace ispg {

void WallSet::add(std::unique_ptr<const Wall> wall, WallProperties properties) {
  if (!wall) throw Error("WallSet::add: no wall given for properties '" + properties.name + "'");
  if (properties.name != wall->name())
    throw InputError("wall '" + wall->name() + "': its properties are named '" + properties.name +
                     "'; a wall and its properties must have the same name");
  if (find(wall->name()) != npos)
    throw InputError("wall '" + wall->name() + "' is defined twice; wall names must be unique");
  check_wall_properties(properties);
  walls_.push_back(std::move(wall));
  properties_.push_back(std::move(properties));
}

std::size_t WallSet::find(const std::string& name) const {
  for (std::size_t i = 0; i < walls_.size(); ++i)
    if (walls_[i]->name() == name) return i;
  return npos;
}

NearestWall WallSet::nearest(const Vec3& x) const {
  NearestWall best{npos, std::numeric_limits<double>::infinity()};
  for (std::size_t i = 0; i < walls_.size(); ++i) {
    const double d = walls_[i]->signed_distance(x);
    if (d < best.signed_distance || best.index == npos) best = {i, d};
  }
  return best;
}

void WallSet::set_max_passes(int passes) {
  if (passes < 1)
    throw Error("WallSet::set_max_passes: " + std::to_string(passes) + " passes; give at least 1");
  max_passes_ = passes;
}

Vec3 WallSet::project_out(const Vec3& x, double min_distance) const {
  if (!(min_distance >= 0.0) || !std::isfinite(min_distance))
    throw Error("WallSet::project_out: min_distance " + std::to_string(min_distance) +
                " must be finite and >= 0");
  // A point moved to exactly min_distance may evaluate a few ulps short of it; that must
  // not count as a violation, or the passes would never settle. The slack is a few
  // rounding errors of the coordinates involved.
  const double slack = 8.0 * std::numeric_limits<double>::epsilon() *
                       (x.cwiseAbs().maxCoeff() + min_distance + 1.0);
  Vec3 p = x;
  for (int pass = 0; pass < max_passes_; ++pass) {
    bool moved = false;
    for (const auto& wall : walls_) {
      const WallPointQuery q = wall->query(p);
      if (q.signed_distance < min_distance - slack) {
        p = q.closest_point + min_distance * q.normal;
        moved = true;
      }
    }
    if (!moved) return p;
  }
  std::ostringstream s;
  s.precision(17);
  s << "cannot place the point (" << x.x() << ", " << x.y() << ", " << x.z()
    << ") at a distance >= " << min_distance << " from every wall within " << max_passes_
    << " passes; after them it is at (" << p.x() << ", " << p.y() << ", " << p.z() << ") with";
  for (const auto& wall : walls_) s << " '" << wall->name() << "': " << wall->signed_distance(p);
  s << ". Check that the walls leave a gap of at least 2 * " << min_distance
    << " wherever the fluid can go";
  throw Error(s.str());
}

Mat3 WallSet::free_slip_subspace(Mat3 (Wall::*invariant)() const) const {
  // The intersection of the walls' invariant subspaces: the null space of sum (I - P_w).
  Mat3 constrained = Mat3::Zero();
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    if (properties_[w].boundary != WallBoundaryCondition::free_slip) return Mat3::Zero();
    constrained += Mat3::Identity() - (walls_[w].get()->*invariant)();
  }
  const Eigen::SelfAdjointEigenSolver<Mat3> eigen(constrained);
  Mat3 free = Mat3::Zero();
  for (int i = 0; i < 3; ++i)
    if (eigen.eigenvalues()[i] < 1e-9) free += eigen.eigenvectors().col(i) * eigen.eigenvectors().col(i).transpose();
  return free;
}

Mat3 WallSet::free_slip_translations() const { return free_slip_subspace(&Wall::invariant_translations); }

Mat3 WallSet::free_slip_rotation_axes() const { return free_slip_subspace(&Wall::invariant_rotation_axes); }

void WallSet::append_mirror_images(std::vector<Vec3>& points, std::size_t count, double reach,
                                   double closest) const {
  std::vector<WallPlane> planes;
  for (std::size_t i = 0; i < count; ++i) {
    planes.clear();
    for (const auto& wall : walls_) wall->near_planes(points[i], reach, planes);
    for (const WallPlane& plane : planes)
      if ((points[i] - plane.point).dot(plane.normal) >= closest) points.push_back(plane.reflect(points[i]));
  }
}

}  // namespace ispg
