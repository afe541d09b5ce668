#include "physics/wall_adhesion/wall_adhesion_module.hpp"

#include <algorithm>
#include <cmath>

#include "framework/core/constants.hpp"
#include "framework/modules/metrics.hpp"
#include "framework/particles/particle_set.hpp"
#include "framework/core/error.hpp"
#include "framework/params/declare.hpp"
#include "framework/run/simulation.hpp"
#include "geometry/surface/contact_line_angle.hpp"
#include "physics/walls/walls_module.hpp"

namespace ispg {

Teuchos::ParameterList WallAdhesionModule::valid_parameters() {
  using namespace params;
  Teuchos::ParameterList v;
  add_boolean(v, "shear", true,
              "Continue the liquid behind each wall at the wall's contact_angle (geometry/surface/wall_images.hpp); "
              "false: a plain mirror image, 90 degrees at every wall whatever its contact_angle");
  // The default, measured on tutorial 01 (11 per edge, density_relaxation 0.05; height,
  // width, angle): tangent +3.89%, -0.92%, 62.38 at 60 degrees and +1.46%, +1.28%, 119.85 at
  // 120; sphere +0.51%, +0.71%, 59.90 and +1.74%, +0.61%, 120.97 (one image per particle;
  // with the arc images of wall_images.cpp +0.67%, +0.67%, 60.00 and +1.75%, +0.61%,
  // 120.98). Without the density relaxation neither is within 1%; at 16 per edge the
  // sphere's 60-degree cap ends at -1.82%, +1.71%, 58.26
  // (benchmarks/results/cap-16-per-edge-f367c9cfce85.txt).
  add_choice(v, "continuation", "sphere", {"sphere", "sphere_disc", "sphere_ball", "tangent"},
             "How the images continue the liquid across a convex contact line (wall_images.hpp): tangent = the "
             "surface's tangent at the wall reflected (exact to second order), sphere = the sphere that meets the "
             "wall at its contact_angle there (exact for a drop at rest without gravity), its sections moved "
             "outwards; sphere_disc = the same sphere, each section at a height scaled to the whole section at that "
             "depth where the sphere widens below the wall (wall_images.hpp: sphere disc); sphere_ball = sphere plus the "
             "sphere's ball as lattice nodes below the deepest image, for caps thinner than the colour support "
             "(wall_images.hpp: sphere ball)");
  add_real(v, "sphere_blend", 0.0, "degree",
           "continuation: sphere gives way to the tangent linearly as the angle of a surface point's own sphere at "
           "the wall departs from the contact_angle by up to this, so that a drop far steeper than its angle is "
           "still drawn to spread (wall_images.hpp: far from the imposed angle); 0: the sphere wherever it reaches",
           0.0, 90.0);
  add_real(v, "first_layer_lift", 0.0, "",
           "Raise the plane the images are reflected across by this fraction of the first particle layer's mean "
           "lift off the wall (wall_images.hpp); 0: the wall's own plane", 0.0, 1.0);
  // Default 0 (off): benchmarks/results/cap-11-per-edge-contact-line-pressure-8de745e.txt (bursts on a
  // receding contact line; the header has the figures).
  add_real(v, "contact_line_pressure", 0.0, "",
           "beta: add beta (cos theta_d - cos theta_s) / h to the curvature of each contact-line particle, theta_d "
           "the angle its particles make with the wall (contact_line_angle.hpp); 0: off", 0.0, 10.0);
  return v;
}

namespace {
ContactLineContinuation continuation_named(const std::string& name) {
  if (name == "sphere") return ContactLineContinuation::sphere;
  if (name == "sphere_disc") return ContactLineContinuation::sphere_disc;
  if (name == "sphere_ball") return ContactLineContinuation::sphere_ball;
  return ContactLineContinuation::tangent;
}
}  // namespace

WallAdhesionModule::WallAdhesionModule(const Teuchos::ParameterList& p, Simulation&)
    : shear_(p.get<bool>("shear")),
      continuation_(continuation_named(p.get<std::string>("continuation"))),
      first_layer_lift_(p.get<double>("first_layer_lift")),
      sphere_blend_(p.get<double>("sphere_blend") * kPi / 180.0),
      contact_line_pressure_(p.get<double>("contact_line_pressure")) {}

void WallAdhesionModule::initialise(Simulation& sim) {
  walls_ = dynamic_cast<const WallsModule*>(sim.find_module("walls"));
  if (walls_ == nullptr || walls_->walls().empty())
    throw InputError("module wall_adhesion needs the module walls with at least one wall (its contact_angle is the "
                     "static contact angle)");
  if (!sim.find_module("surface_tension"))
    throw InputError("module wall_adhesion acts through the surface tension's curvature: add the module "
                     "surface_tension (estimator: colour)");
}

std::vector<WettingWall> WallAdhesionModule::wetting_walls() const {
  std::vector<WettingWall> out;
  if (walls_ == nullptr) return out;
  const WallSet& set = walls_->walls();
  for (std::size_t w = 0; w < set.size(); ++w)
    out.push_back(
        {&set.wall(w), shear_ ? set.properties(w).contact_angle_deg * kPi / 180.0 : 0.5 * kPi, continuation_,
         first_layer_lift_, sphere_blend_});
  return out;
}

std::vector<double> WallAdhesionModule::contact_line_curvature(const ParticleSet& ps, const std::vector<Vec3>& position,
                                                               const std::vector<Vec3>& outward,
                                                               const std::vector<int>& owner,
                                                               const std::vector<double>& kappa) const {
  std::vector<double> added(owner.size(), 0.0);
  if (walls_ == nullptr) return added;
  const WallSet& set = walls_->walls();
  const auto& wall_normal = ps.vector(walls_->wall_normal_field());
  const auto& wall_index = ps.integer(walls_->wall_index_field());
  std::vector<ContactLinePoint> line;
  double h = 0;
  for (std::size_t i = 0; i < owner.size(); ++i) {
    const int p = owner[i];
    if (!(ps.flags()[p] & kWallContact)) continue;
    const auto w = static_cast<std::size_t>(wall_index[p]);
    line.push_back({static_cast<int>(i), wall_normal[p], set.wall(w).signed_distance(ps.position()[p]), kappa[i]});
    h = std::max(h, ps.spacing()[p]);
  }
  ContactLineAngleSettings settings;
  settings.spacing = h;
  const std::vector<double> theta = contact_line_angles(position, outward, line, settings);
  double sum = 0;
  long count = 0;
  for (std::size_t k = 0; k < line.size(); ++k) {
    if (!std::isfinite(theta[k])) continue;
    const auto i = static_cast<std::size_t>(line[k].point);  // the surface point, owned particle owner[i]
    const int p = owner[i];
    const double theta_s = set.properties(static_cast<std::size_t>(wall_index[p])).contact_angle_deg * kPi / 180.0;
    added[i] = contact_line_pressure_ * (std::cos(theta[k]) - std::cos(theta_s)) / ps.spacing()[p];
    sum += theta[k] * 180.0 / kPi;
    ++count;
  }
  mean_contact_line_angle_ = count > 0 ? sum / count : 0.0;
  contact_line_particles_ = count;
  return added;
}

void WallAdhesionModule::add_metrics(const Simulation&, Metrics& m) const {
  m.set("contact_line_angle", mean_contact_line_angle_, "degree",
        "mean angle the particles make with the wetting walls at the contact-line particles (contact_line_angle.hpp)");
  m.set("contact_line_particles", double(contact_line_particles_), "", "contact-line particles read");
}

}  // namespace ispg
