#include "geometry/walls/box_faces.hpp"

#include <cmath>
#include <sstream>

#include "framework/core/error.hpp"

namespace ispg {

BoxFace nearest_box_face(const Vec3& lower, const Vec3& upper, const Vec3& x) {
  BoxFace best{0, false, x[0] - lower[0]};
  for (int d = 0; d < 3; ++d) {
    const double to_lower = x[d] - lower[d];
    const double to_upper = upper[d] - x[d];
    // Strict comparisons keep the first face found on a tie (see the header).
    if (to_lower < best.inner_distance) best = {d, false, to_lower};
    if (to_upper < best.inner_distance) best = {d, true, to_upper};
  }
  return best;
}

void check_box_corners(const std::string& wall_name, const Vec3& lower, const Vec3& upper) {
  static const char* axis_names[3] = {"x", "y", "z"};
  for (int d = 0; d < 3; ++d) {
    if (!std::isfinite(lower[d]) || !std::isfinite(upper[d]) || !(lower[d] < upper[d])) {
      std::ostringstream s;
      s << "wall '" << wall_name << "', keys 'min' and 'max': on the " << axis_names[d]
        << " axis min = " << lower[d] << " and max = " << upper[d]
        << "; the box needs finite corners with min < max on every axis";
      throw InputError(s.str());
    }
  }
}

}  // namespace ispg
