#pragma once
// Module "wall_adhesion": the static contact angle of paper Eq. 13 at every wall of the
// module "walls", each at its own angle (the walls' contact_angle, the SCA card; 90 degrees
// by default), so a pad and a solder mask can differ.
//
// The angle enters the surface tension's curvature: the colour function of the estimator
// "colour" continues the liquid behind each wall as images of its particles, sheared along
// the wall so that the level set crosses the wall at the wall's angle
// (geometry/surface/wall_images.hpp derives the map; `continuation` chooses how the images
// follow a curved contact line: as the sphere that meets the wall at the angle there, the
// default, or by the surface's tangent at the wall). A liquid that meets the wall at a larger
// angle than that gets a lower surface pressure near the contact line and spreads, one
// that meets it at a smaller angle retracts, until the shape is the equilibrium one. The
// module has no stage of its own: surface_tension asks it for the wetting walls each step.
//
// With contact_line_pressure > 0 the module also acts at the particle scale, where the
// smoothed curvature does not reach: at each contact-line particle (a free-surface particle
// on a wetting wall) it reads the angle the particles make with the wall
// (geometry/surface/contact_line_angle.hpp) and adds to the curvature there
//   dkappa = beta (cos theta_d - cos theta_s) / h,
// the unbalanced Young force gamma (cos theta_s - cos theta_d) per unit length of contact
// line taken up by a particle's cross-section h^2 over its length h along the line (beta = 1):
// a contact line steeper than theta_s gets a lower pressure and advances, a flatter one
// recedes. At theta_d = theta_s it adds nothing, so it does not move the equilibrium the
// images impose. Measured on tutorial 01 (11 per edge, 8 ms; benchmarks/results/
// cap-11-per-edge-contact-line-pressure-8de745e.txt): at 60 degrees beta 1 takes the
// particles' angle from 69.55 to 60.34 degrees with the shape's at 59.90, but height and
// width go from +0.67%, +0.67% to +1.44%, +1.64%; at 90 degrees beta 0.3 ends at 92.21
// (93.33 without), beta 1 burst at 2.47 ms; at 120 and 150 degrees, where the cube's base
// dewets, beta 1 and 0.3 burst within 0.3 ms. Hence off by default.
//
// Without this module a wall is gas to the colour function: the level set rounds off along
// the wetted wall and lifts the liquid from it (measured: an 11-per-edge cube on a
// free-slip pad blew up at t = 1.01 in the units of tests/verification/cube_to_sphere.yaml).
#include <Teuchos_ParameterList.hpp>

#include <vector>

#include "framework/modules/module.hpp"
#include "geometry/surface/wall_images.hpp"

namespace ispg {

class ParticleSet;
class WallsModule;

class WallAdhesionModule : public Module {
 public:
  static Teuchos::ParameterList valid_parameters();
  WallAdhesionModule(const Teuchos::ParameterList& params, Simulation& sim);

  std::vector<Stage> stages() const override { return {}; }
  void initialise(Simulation& sim) override;
  void run(Stage, Simulation&) override {}

  /// Every wall with its static contact angle (radians), or 90 degrees at every wall when
  /// `shear` is off (the plain mirror, kept to measure what the shear does).
  std::vector<WettingWall> wetting_walls() const;

  /// The header's dkappa at each of the first `owner.size()` surface points (owned particles
  /// owner[i]); 0 where a point is not at a contact line, and everywhere with
  /// contact_line_pressure 0 (the angle is still read, for the metric contact_line_angle). `position` and `outward` are every
  /// free-surface point (own, then ghost), `kappa` the smoothed curvature of the own ones.
  std::vector<double> contact_line_curvature(const ParticleSet& particles, const std::vector<Vec3>& position,
                                             const std::vector<Vec3>& outward, const std::vector<int>& owner,
                                             const std::vector<double>& kappa) const;
  void add_metrics(const Simulation& sim, Metrics& metrics) const override;

 private:
  bool shear_;
  ContactLineContinuation continuation_;
  double first_layer_lift_;
  double sphere_blend_;  ///< radians (wall_images.hpp: far from the imposed angle)
  double contact_line_pressure_;
  mutable double mean_contact_line_angle_ = 0;  ///< degrees, over the last step's contact-line particles
  mutable long contact_line_particles_ = 0;
  const WallsModule* walls_ = nullptr;
};

}  // namespace ispg
