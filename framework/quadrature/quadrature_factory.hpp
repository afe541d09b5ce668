#pragma once
// Creates quadrature schemes by name; the registry of schemes.
#include <memory>
#include <string>
#include <vector>

#include "framework/quadrature/quadrature.hpp"

namespace ispg {

/// "direct_nodal".
std::vector<std::string> quadrature_names();
/// The scheme of that name; throws ispg::Error listing the valid names otherwise.
std::unique_ptr<Quadrature> make_quadrature(const std::string& name);

}  // namespace ispg
