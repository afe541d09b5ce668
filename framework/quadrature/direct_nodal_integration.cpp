#include "framework/quadrature/direct_nodal_integration.hpp"

#include <string>

#include "framework/core/error.hpp"

namespace ispg {

void DirectNodalIntegration::build(const QuadratureInput& input, QuadratureRule& rule) const {
  const std::string who = "direct nodal integration: ";
  if (!input.positions || !input.volumes || !input.particle_shape) {
    throw Error(who + "the input needs particle positions, volumes and the MLS table at the particles");
  }
  const int n = input.num_points;
  const ShapeFunctionTable& table = *input.particle_shape;
  if (n < 0 || n > static_cast<int>(input.positions->size()) || n > static_cast<int>(input.volumes->size())) {
    throw Error(who + std::to_string(n) + " integration points requested, but there are " +
                std::to_string(input.positions->size()) + " positions and " +
                std::to_string(input.volumes->size()) + " volumes");
  }
  if (table.num_points() < n) {
    throw Error(who + "the MLS table has " + std::to_string(table.num_points()) + " rows for " +
                std::to_string(n) + " particles; compute it at every integrated particle");
  }
  if (table.order < 1) {
    throw Error(who + "the MLS table holds values only (order 0); the weak form needs gradients, "
                "compute it with derivative_order >= 1");
  }
  rule.point.assign(input.positions->begin(), input.positions->begin() + n);
  rule.weight.assign(input.volumes->begin(), input.volumes->begin() + n);
  rule.particle.resize(n);
  for (int p = 0; p < n; ++p) {
    if (!(rule.weight[p] > 0.0)) {
      throw Error(who + "particle " + std::to_string(p) + " has volume " + std::to_string(rule.weight[p]) +
                  "; volumes must be > 0");
    }
    rule.particle[p] = p;
  }
  rule.borrow_shape(table);
}

}  // namespace ispg
