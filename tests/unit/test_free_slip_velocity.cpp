// WallsModule::free_slip_velocity (walls.contact_line_velocity) on tutorial 01's cube and
// its pad (normal +z): a wall particle under the free surface loses only a velocity into the
// pad; a contact-line particle (wall and free surface) keeps only its velocity along the pad
// with the default, tangential, and is treated as the others with outflow, so that a
// receding line can lift off (walls_module.hpp: receding contact lines).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "framework/core/error.hpp"
#include "physics/walls/walls_module.hpp"
#include "tests/support/case_simulation.hpp"

namespace ispg {
namespace {

struct PadParticles {
  int contact_line = -1;   ///< a wall particle flagged as on the free surface
  int under_surface = -1;  ///< a wall particle that is not
};

PadParticles pick_pad_particles(ParticleSet& ps) {
  PadParticles picked;
  for (int p = 0; p < ps.num_owned(); ++p) {
    if (!(ps.flags()[p] & kWallContact)) continue;
    if (picked.contact_line < 0) picked.contact_line = p;
    else if (picked.under_surface < 0) picked.under_surface = p;
  }
  if (picked.contact_line >= 0) ps.flags()[picked.contact_line] |= kFreeSurface;
  if (picked.under_surface >= 0) ps.flags()[picked.under_surface] &= ~kFreeSurface;
  return picked;
}

void expect_vectors_equal(const Vec3& actual, const Vec3& expected) {
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(actual[c], expected[c], 1e-15) << "component " << c;
}

// The velocities a contact-line particle and a wall particle under the surface keep of
// `away` from the pad and `into` it, under the case with `overrides`; a contact line keeps
// `away` whole when `contact_line_leaves`, else its part along the pad.
void expect_free_slip_rule(const std::vector<std::string>& overrides, bool contact_line_leaves) {
  Communicator comm;
  const auto simulation = simulation_of_case("tutorials/01_solder_cube_to_cap/case.yaml", comm, overrides);
  Simulation& sim = *simulation;
  const WallsModule& walls = classified_walls(sim);
  auto& ps = sim.particles();
  const PadParticles picked = pick_pad_particles(ps);
  ASSERT_GE(picked.contact_line, 0);
  ASSERT_GE(picked.under_surface, 0);
  const Vec3 away(0.3, -0.2, 0.5), into(0.3, -0.2, -0.5), along(0.3, -0.2, 0.0);
  EXPECT_EQ(walls.contact_line_leaves(), contact_line_leaves);
  expect_vectors_equal(walls.free_slip_velocity(ps, picked.contact_line, away), contact_line_leaves ? away : along);
  expect_vectors_equal(walls.free_slip_velocity(ps, picked.contact_line, into), along);
  expect_vectors_equal(walls.free_slip_velocity(ps, picked.under_surface, away), away);
  expect_vectors_equal(walls.free_slip_velocity(ps, picked.under_surface, into), along);
}

TEST(FreeSlipVelocity, TangentialHoldsTheContactLineOnThePadAndLetsTheOthersLeave) {
  expect_free_slip_rule({}, false);
}

TEST(FreeSlipVelocity, OutflowLetsTheContactLineLeaveThePadButNotEnterIt) {
  expect_free_slip_rule({"modules.walls.contact_line_velocity=outflow"}, true);
}

TEST(FreeSlipVelocity, AnUnknownContactLineVelocityIsAnInputError) {
  Communicator comm;
  EXPECT_THROW(simulation_of_case("tutorials/01_solder_cube_to_cap/case.yaml", comm,
                                  {"modules.walls.contact_line_velocity=sideways"}),
               InputError);
}

}  // namespace
}  // namespace ispg
