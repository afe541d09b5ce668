#pragma once
// Quadratic B-spline with spherical support, W = C w(|r ./ a|), written on z in [0, 1):
//   w(z) = 3/4 - 9/4 z^2      for 0 <= z <= 1/3
//        = 9/8 (1 - z)^2      for 1/3 < z < 1
// (the degree-2 B-spline of support [-3/2, 3/2] with s = 3z/2). It is C1 only: w'' jumps
// at z = 1/3 and at z = 1, so Hessians of the kernel and of MLS shape functions built on
// it are piecewise continuous. w'(0) = 0 keeps the gradient defined at the node itself
// (unlike the SPH "quadratic" kernel of Johnson et al., which has a cusp there).
#include "framework/kernels/kernel.hpp"
#include "framework/kernels/radial_profile.hpp"

namespace ispg {

struct QuadraticSplineProfile {
  static constexpr double kLineIntegral = 2.0 / 3.0;          // 2 * (2/9 + 1/9)
  static constexpr double kBallIntegral = 4.0 * kPi / 27.0;   // 4 pi * 1/27

  static double value(double z) {
    if (z <= 1.0 / 3.0) return 0.75 - 2.25 * z * z;
    if (z < 1.0) {
      const double u = 1.0 - z;
      return 1.125 * u * u;
    }
    return 0.0;
  }

  static ProfileDerivatives derivatives(double z) {
    ProfileDerivatives p;
    if (z <= 1.0 / 3.0) {
      p.w = 0.75 - 2.25 * z * z;
      p.dw_over_z = -4.5;
      p.d2w = -4.5;
    } else {
      const double u = 1.0 - z;
      p.w = 1.125 * u * u;
      p.dw_over_z = -2.25 * u / z;
      p.d2w = 2.25;
    }
    return p;
  }
};

class QuadraticSplineSphereKernel final : public Kernel {
 public:
  static constexpr const char* kName = "quadratic_sphere";

  std::string name() const override { return kName; }
  bool box_support() const override { return false; }
  int continuity() const override { return 1; }
  double value(const Vec3& r, const Vec3& a) const override { return evaluate_inline<0>(r, a).value; }
  KernelDerivatives evaluate(const Vec3& r, const Vec3& a, int order) const override;

  static bool inside(const Vec3& r, const Vec3& a) { return inside_spherical_support(r, a); }
  template <int Order>
  static KernelDerivatives evaluate_inline(const Vec3& r, const Vec3& a) {
    return evaluate_spherical<QuadraticSplineProfile, Order>(r, a);
  }
};

}  // namespace ispg
