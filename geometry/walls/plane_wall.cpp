#include "geometry/walls/plane_wall.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "framework/core/error.hpp"

namespace ispg {

PlaneWall::PlaneWall(std::string name, const Vec3& point, const Vec3& normal)
    : Wall(std::move(name)), point_(point), normal_(normal) {
  const double length = normal.norm();
  // A normal that is zero (or not finite) gives no fluid side at all.
  if (!(length > 0.0) || !std::isfinite(length)) {
    std::ostringstream s;
    s << "wall '" << this->name() << "', key 'normal': the plane's normal [" << normal.x() << ", "
      << normal.y() << ", " << normal.z()
      << "] has no direction; give a nonzero vector pointing into the fluid, e.g. [0, 0, 1]";
    throw InputError(s.str());
  }
  normal_ /= length;
}

WallPointQuery PlaneWall::query(const Vec3& x) const {
  const double distance = (x - point_).dot(normal_);
  return {distance, x - distance * normal_, normal_};
}

BoundingBox PlaneWall::bounding_box() const {
  BoundingBox box = BoundingBox::everything();
  for (int d = 0; d < 3; ++d) {
    const int a = (d + 1) % 3, b = (d + 2) % 3;
    if (normal_[a] == 0.0 && normal_[b] == 0.0) {
      box.lower[d] = point_[d];
      box.upper[d] = point_[d];
    }
  }
  return box;
}

}  // namespace ispg
