#pragma once
// Wendland's C2 function for 3D (Wendland 1995), spherical support, on z in [0, 1):
//   w(z) = (1 - z)^4 (1 + 4 z),  w'(z)/z = -20 (1 - z)^3,  w''(z) = 20 (1 - z)^2 (4 z - 1).
// Positive definite as a radial function in 3D, C2 everywhere.
#include "framework/kernels/kernel.hpp"
#include "framework/kernels/radial_profile.hpp"

namespace ispg {

struct WendlandC2Profile {
  static constexpr double kLineIntegral = 2.0 / 3.0;         // 2 * 1/3
  static constexpr double kBallIntegral = 2.0 * kPi / 21.0;  // 4 pi * 1/42

  static double value(double z) {
    if (z >= 1.0) return 0.0;
    const double u = 1.0 - z;
    const double u2 = u * u;
    return u2 * u2 * (1.0 + 4.0 * z);
  }

  static ProfileDerivatives derivatives(double z) {
    ProfileDerivatives p;
    const double u = 1.0 - z;
    const double u2 = u * u;
    p.w = u2 * u2 * (1.0 + 4.0 * z);
    p.dw_over_z = -20.0 * u2 * u;
    p.d2w = 20.0 * u2 * (4.0 * z - 1.0);
    return p;
  }
};

class WendlandC2Kernel final : public Kernel {
 public:
  static constexpr const char* kName = "wendland_c2";

  std::string name() const override { return kName; }
  bool box_support() const override { return false; }
  int continuity() const override { return 2; }
  double value(const Vec3& r, const Vec3& a) const override { return evaluate_inline<0>(r, a).value; }
  KernelDerivatives evaluate(const Vec3& r, const Vec3& a, int order) const override;

  static bool inside(const Vec3& r, const Vec3& a) { return inside_spherical_support(r, a); }
  template <int Order>
  static KernelDerivatives evaluate_inline(const Vec3& r, const Vec3& a) {
    return evaluate_spherical<WendlandC2Profile, Order>(r, a);
  }
};

}  // namespace ispg
