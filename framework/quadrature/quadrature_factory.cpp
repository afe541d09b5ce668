#include "framework/quadrature/quadrature_factory.hpp"

#include "framework/core/error.hpp"
#include "framework/quadrature/direct_nodal_integration.hpp"

namespace ispg {

std::vector<std::string> quadrature_names() { return {DirectNodalIntegration::kName}; }

std::unique_ptr<Quadrature> make_quadrature(const std::string& name) {
  if (name == DirectNodalIntegration::kName) return std::make_unique<DirectNodalIntegration>();
  std::string valid;
  for (const std::string& n : quadrature_names()) valid += (valid.empty() ? "" : ", ") + n;
  throw Error("unknown quadrature '" + name + "'; valid quadratures are: " + valid);
}

}  // namespace ispg
