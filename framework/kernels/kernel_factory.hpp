#pragma once
// Creates kernels by name. The list below is the single registry of kernels: a kernel
// added to the framework is added to kernel_names(), make_kernel() and kernel_dispatch.hpp.
#include <memory>
#include <string>
#include <vector>

#include "framework/kernels/kernel.hpp"

namespace ispg {

/// "cubic_box", "cubic_sphere", "quadratic_sphere", "wendland_c2".
std::vector<std::string> kernel_names();

/// The kernel of that name; throws ispg::Error listing the valid names otherwise.
std::unique_ptr<Kernel> make_kernel(const std::string& name);

}  // namespace ispg
