#include "framework/kernels/cubic_spline_box_kernel.hpp"

namespace ispg {

KernelDerivatives CubicSplineBoxKernel::evaluate(const Vec3& r, const Vec3& a, int order) const {
  return evaluate_with_order<CubicSplineBoxKernel>(r, a, order, kName);
}

}  // namespace ispg
