#include "framework/kernels/quadratic_spline_sphere_kernel.hpp"

namespace ispg {

KernelDerivatives QuadraticSplineSphereKernel::evaluate(const Vec3& r, const Vec3& a, int order) const {
  return evaluate_with_order<QuadraticSplineSphereKernel>(r, a, order, kName);
}

}  // namespace ispg
