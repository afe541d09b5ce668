#pragma once
// What the flow solver needs to know about a wall besides its shape: the boundary
// condition and the static contact angle (cards SBC and SCA of
// *DEFINE_FP_TO_SURFACE_COUPLING in the paper).
#include <string>

namespace ispg {

/// SBC: 0 free slip (no tangential friction), 1 no slip (the fluid sticks to the wall).
enum class WallBoundaryCondition { free_slip = 0, no_slip = 1 };

/// Range of the static contact angle accepted from input, in degrees. Angles near 0 or
/// 180 degrees (complete wetting or complete non-wetting) are outside what the wall
/// adhesion model is meant for.
constexpr double kMinContactAngleDeg = 5.0;
constexpr double kMaxContactAngleDeg = 175.0;

struct WallProperties {
  std::string name;  ///< the wall's name (matches Wall::name())
  WallBoundaryCondition boundary = WallBoundaryCondition::no_slip;
  /// SCA: the static (equilibrium) contact angle in degrees, measured through the liquid
  /// (< 90 wetting, > 90 non-wetting).
  double contact_angle_deg = 90.0;
};

/// Throws ispg::InputError naming the wall and the key 'contact_angle' unless the angle is
/// within [kMinContactAngleDeg, kMaxContactAngleDeg].
void check_wall_properties(const WallProperties& properties);

/// "free_slip" or "no_slip", the case-file spelling.
const char* to_string(WallBoundaryCondition boundary);

}  // namespace ispg
