#pragma once
// Calls a generic loop body once with a kernel evaluator whose type is the concrete
// kernel, so that kernel evaluation is inlined in hot loops instead of being a virtual
// call per node pair. A kernel the framework does not know (a user's subclass) falls back
// to an evaluator that calls the virtual interface.
//
// An evaluator E provides
//   bool E::inside(const Vec3& r, const Vec3& a) const;
//   template <int Order> KernelDerivatives E::evaluate(const Vec3& r, const Vec3& a) const;
#include <utility>

#include "framework/kernels/cubic_spline_box_kernel.hpp"
#include "framework/kernels/cubic_spline_sphere_kernel.hpp"
#include "framework/kernels/kernel.hpp"
#include "framework/kernels/quadratic_spline_sphere_kernel.hpp"
#include "framework/kernels/wendland_c2_kernel.hpp"

namespace ispg {

template <class ConcreteKernel>
struct InlineKernelEvaluator {
  bool inside(const Vec3& r, const Vec3& a) const { return ConcreteKernel::inside(r, a); }
  template <int Order>
  KernelDerivatives evaluate(const Vec3& r, const Vec3& a) const {
    return ConcreteKernel::template evaluate_inline<Order>(r, a);
  }
};

struct VirtualKernelEvaluator {
  const Kernel* kernel;
  bool inside(const Vec3& r, const Vec3& a) const { return kernel->in_support(r, a); }
  template <int Order>
  KernelDerivatives evaluate(const Vec3& r, const Vec3& a) const {
    return kernel->evaluate(r, a, Order);
  }
};

template <class Body>
decltype(auto) dispatch_kernel(const Kernel& kernel, Body&& body) {
  if (dynamic_cast<const CubicSplineBoxKernel*>(&kernel))
    return std::forward<Body>(body)(InlineKernelEvaluator<CubicSplineBoxKernel>{});
  if (dynamic_cast<const CubicSplineSphereKernel*>(&kernel))
    return std::forward<Body>(body)(InlineKernelEvaluator<CubicSplineSphereKernel>{});
  if (dynamic_cast<const QuadraticSplineSphereKernel*>(&kernel))
    return std::forward<Body>(body)(InlineKernelEvaluator<QuadraticSplineSphereKernel>{});
  if (dynamic_cast<const WendlandC2Kernel*>(&kernel))
    return std::forward<Body>(body)(InlineKernelEvaluator<WendlandC2Kernel>{});
  return std::forward<Body>(body)(VirtualKernelEvaluator{&kernel});
}

}  // namespace ispg
