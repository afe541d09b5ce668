#pragma once
// The cubic B-spline profile (C2), written on z = |r| / a in [0, 1):
//   w(z) = 2/3 - 4 z^2 + 4 z^3      for 0 <= z <= 1/2
//        = 4/3 (1 - z)^3            for 1/2 < z < 1
// This is the standard meshfree form (support radius a = 2h of the SPH M4 spline) used by
// LS-DYNA's SPG/ISPG. w, w' and w'' are continuous at z = 1/2 and vanish at z = 1.
#include "framework/kernels/radial_profile.hpp"

namespace ispg {

struct CubicSplineProfile {
  static constexpr double kLineIntegral = 0.5;         // 2 * 1/4
  static constexpr double kBallIntegral = kPi / 12.0;  // 4 pi * 1/48

  static double value(double z) {
    if (z <= 0.5) return 2.0 / 3.0 - 4.0 * z * z + 4.0 * z * z * z;
    if (z < 1.0) {
      const double u = 1.0 - z;
      return 4.0 / 3.0 * u * u * u;
    }
    return 0.0;
  }

  static ProfileDerivatives derivatives(double z) {
    ProfileDerivatives p;
    if (z <= 0.5) {
      p.w = 2.0 / 3.0 - 4.0 * z * z + 4.0 * z * z * z;
      p.dw_over_z = -8.0 + 12.0 * z;
      p.d2w = -8.0 + 24.0 * z;
    } else {
      const double u = 1.0 - z;
      p.w = 4.0 / 3.0 * u * u * u;
      p.dw_over_z = -4.0 * u * u / z;
      p.d2w = 8.0 * u;
    }
    return p;
  }
};

}  // namespace ispg
