// The shift correction of velocity_update.hpp (take_fields_at_shift): on a jittered ball
// carrying a linear velocity and a linear pressure, which the linear-basis MLS functions
// reproduce with their gradients, a shifted particle must take exactly the fields of the
// point it is shifted to.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "framework/discretization/discretization.hpp"
#include "framework/run/simulation.hpp"
#include "physics/incompressible/flow_fields.hpp"
#include "physics/incompressible/velocity_update.hpp"
#include "tests/support/case_simulation.hpp"

namespace ispg {
namespace {

const std::string kCase = "tests/cases/free_ball.yaml";

TEST(ShiftCorrection, AShiftedParticleTakesTheLinearFieldsOfItsNewPoint) {
  Communicator comm;
  const auto simulation = simulation_of_case(kCase, comm);
  Simulation& sim = *simulation;
  auto& ps = sim.particles();
  const FlowFields f = FlowFields::add_to(ps);

  Mat3 G;
  G << 0.3, -1.2, 0.5, 0.7, 0.1, -0.4, -0.2, 0.9, -0.4;
  const Vec3 b(0.25, -0.5, 1.0), c(2.0, -3.0, 0.5);
  const auto velocity = [&](const Vec3& x) { return Vec3(G * x + b); };
  const auto pressure = [&](const Vec3& x) { return c.dot(x) + 4.0; };
  auto& V = ps.vector(f.velocity_coefficient);
  for (int p = 0; p < ps.num_local(); ++p) {
    V[p] = velocity(ps.position()[p]);
    ps.pressure()[p] = pressure(ps.position()[p]);
  }
  std::vector<Vec3> shift(ps.num_owned());
  for (int p = 0; p < ps.num_owned(); ++p) {
    const Vec3& x = ps.position()[p];
    ps.velocity()[p] = velocity(x);
    ps.smoothed_velocity()[p] = velocity(x);
    shift[p] = 0.01 * Vec3(std::sin(7 * x.y()), std::cos(5 * x.z()), std::sin(3 * x.x() + 1));
  }
  const ShapeFunctionTable& shape = sim.discretization().shape_functions(ps, 1);
  take_fields_at_shift(ps, shape, V, shift, nullptr);

  double worst_velocity = 0, worst_pressure = 0, moved = 0;
  for (int p = 0; p < ps.num_owned(); ++p) {
    const Vec3 y = ps.position()[p] + shift[p];
    worst_velocity = std::max(worst_velocity, (ps.velocity()[p] - velocity(y)).norm());
    worst_velocity = std::max(worst_velocity, (ps.smoothed_velocity()[p] - velocity(y)).norm());
    worst_pressure = std::max(worst_pressure, std::abs(ps.pressure()[p] - pressure(y)));
    moved = std::max(moved, (velocity(y) - velocity(ps.position()[p])).norm());
  }
  EXPECT_GT(comm.max(moved), 1e-3);  // the shift changes the fields by much more than the tolerance
  EXPECT_LT(comm.max(worst_velocity), 1e-10);
  EXPECT_LT(comm.max(worst_pressure), 1e-10);
}

}  // namespace
}  // namespace ispg
