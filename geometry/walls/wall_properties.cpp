#include "geometry/walls/wall_properties.hpp"

#include <sstream>

#include "framework/core/error.hpp"

namespace ispg {

void check_wall_properties(const WallProperties& properties) {
  const double angle = properties.contact_angle_deg;
  if (!(angle >= kMinContactAngleDeg && angle <= kMaxContactAngleDeg)) {
    std::ostringstream s;
    s << "wall '" << properties.name << "', key 'contact_angle': " << angle
      << " degrees is outside the valid range [" << kMinContactAngleDeg << ", "
      << kMaxContactAngleDeg << "] (measured through the liquid)";
    throw InputError(s.str());
  }
}

const char* to_string(WallBoundaryCondition boundary) {
  return boundary == WallBoundaryCondition::free_slip ? "free_slip" : "no_slip";
}

}  // namespace ispg
