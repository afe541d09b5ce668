#include "physics/gravity/gravity_module.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "framework/params/declare.hpp"
#include "framework/run/simulation.hpp"

namespace ispg {

Teuchos::ParameterList GravityModule::valid_parameters() {
  using namespace params;
  Teuchos::ParameterList v;
  add_real_array(v, "acceleration", {0.0, 0.0, -9.81}, "length/time^2", "The gravitational acceleration g", 3);
  return v;
}

GravityModule::GravityModule(const Teuchos::ParameterList& p, Simulation& sim) {
  const auto g = p.get<Teuchos::Array<double>>("acceleration");
  g_ = Vec3(g[0], g[1], g[2]);
  body_acceleration_ = sim.particles().add_vector(
      {"body_acceleration", FieldType::Vector, "length/time^2", "sum of the body forces per unit mass", false, false});
}

void GravityModule::run(Stage, Simulation& sim) {
  auto& a = sim.particles().vector(body_acceleration_);
  for (int p = 0; p < sim.particles().num_owned(); ++p) a[p] += g_;
}

double GravityModule::max_time_step(const Simulation& sim) const {
  const double g = g_.norm();
  if (g == 0) return std::numeric_limits<double>::infinity();
  double h = std::numeric_limits<double>::infinity();
  const auto& ps = sim.particles();
  for (int p = 0; p < ps.num_owned(); ++p) h = std::min(h, ps.spacing()[p]);
  return std::sqrt(sim.comm().min(h) / g);
}

}  // namespace ispg
