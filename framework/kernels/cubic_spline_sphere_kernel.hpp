#pragma once
// Cubic B-spline with spherical (ellipsoidal for unequal a_i) support: W = C w(|r ./ a|). C2.
#include "framework/kernels/cubic_spline_profile.hpp"
#include "framework/kernels/kernel.hpp"

namespace ispg {

class CubicSplineSphereKernel final : public Kernel {
 public:
  static constexpr const char* kName = "cubic_sphere";

  std::string name() const override { return kName; }
  bool box_support() const override { return false; }
  int continuity() const override { return 2; }
  double value(const Vec3& r, const Vec3& a) const override { return evaluate_inline<0>(r, a).value; }
  KernelDerivatives evaluate(const Vec3& r, const Vec3& a, int order) const override;

  static bool inside(const Vec3& r, const Vec3& a) { return inside_spherical_support(r, a); }
  template <int Order>
  static KernelDerivatives evaluate_inline(const Vec3& r, const Vec3& a) {
    return evaluate_spherical<CubicSplineProfile, Order>(r, a);
  }
};

}  // namespace ispg
