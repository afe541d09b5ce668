#pragma once
// Cubic B-spline with box (tensor-product) support: W = C w(|r_x|/a_x) w(|r_y|/a_y) w(|r_z|/a_z).
// LS-DYNA's default for SPG/ISPG (BOX option of *SECTION_FPD). C2.
#include "framework/kernels/cubic_spline_profile.hpp"
#include "framework/kernels/kernel.hpp"

namespace ispg {

class CubicSplineBoxKernel final : public Kernel {
 public:
  static constexpr const char* kName = "cubic_box";

  std::string name() const override { return kName; }
  bool box_support() const override { return true; }
  int continuity() const override { return 2; }
  double value(const Vec3& r, const Vec3& a) const override { return evaluate_inline<0>(r, a).value; }
  KernelDerivatives evaluate(const Vec3& r, const Vec3& a, int order) const override;

  // Inline forms for loops that dispatch on the kernel type once (see kernel_dispatch.hpp).
  static bool inside(const Vec3& r, const Vec3& a) { return inside_box_support(r, a); }
  template <int Order>
  static KernelDerivatives evaluate_inline(const Vec3& r, const Vec3& a) {
    return evaluate_box<CubicSplineProfile, Order>(r, a);
  }
};

}  // namespace ispg
