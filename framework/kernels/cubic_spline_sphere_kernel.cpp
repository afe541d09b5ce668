#include "framework/kernels/cubic_spline_sphere_kernel.hpp"

namespace ispg {

KernelDerivatives CubicSplineSphereKernel::evaluate(const Vec3& r, const Vec3& a, int order) const {
  return evaluate_with_order<CubicSplineSphereKernel>(r, a, order, kName);
}

}  // namespace ispg
