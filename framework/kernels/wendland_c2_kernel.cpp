#include "framework/kernels/wendland_c2_kernel.hpp"

namespace ispg {

KernelDerivatives WendlandC2Kernel::evaluate(const Vec3& r, const Vec3& a, int order) const {
  return evaluate_with_order<WendlandC2Kernel>(r, a, order, kName);
}

}  // namespace ispg
