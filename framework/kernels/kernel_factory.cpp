#include "framework/kernels/kernel_factory.hpp"

#include "framework/core/error.hpp"
#include "framework/kernels/cubic_spline_box_kernel.hpp"
#include "framework/kernels/cubic_spline_sphere_kernel.hpp"
#include "framework/kernels/quadratic_spline_sphere_kernel.hpp"
#include "framework/kernels/wendland_c2_kernel.hpp"

namespace ispg {

std::vector<std::string> kernel_names() {
  return {CubicSplineBoxKernel::kName, CubicSplineSphereKernel::kName,
          QuadraticSplineSphereKernel::kName, WendlandC2Kernel::kName};
}

std::unique_ptr<Kernel> make_kernel(const std::string& name) {
  if (name == CubicSplineBoxKernel::kName) return std::make_unique<CubicSplineBoxKernel>();
  if (name == CubicSplineSphereKernel::kName) return std::make_unique<CubicSplineSphereKernel>();
  if (name == QuadraticSplineSphereKernel::kName) return std::make_unique<QuadraticSplineSphereKernel>();
  if (name == WendlandC2Kernel::kName) return std::make_unique<WendlandC2Kernel>();
  std::string valid;
  for (const std::string& n : kernel_names()) valid += (valid.empty() ? "" : ", ") + n;
  throw Error("unknown kernel '" + name + "'; valid kernels are: " + valid);
}

}  // namespace ispg
