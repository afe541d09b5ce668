#include "framework/kernels/kernel.hpp"

#include "framework/core/error.hpp"
#include "framework/kernels/support_shape.hpp"

namespace ispg {

Kernel::~Kernel() = default;

bool Kernel::in_support(const Vec3& r, const Vec3& a) const {
  return box_support() ? inside_box_support(r, a) : inside_spherical_support(r, a);
}

void check_derivative_order(int order, const std::string& who) {
  if (order < 0 || order > 2) {
    throw Error(who + ": derivative order " + std::to_string(order) +
                " is not available; valid orders are 0 (value), 1 (gradient) and 2 (Hessian)");
  }
}

}  // namespace ispg
