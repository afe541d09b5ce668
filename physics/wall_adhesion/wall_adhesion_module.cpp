#include "physics/wall_adhesion/wall_adhesion_module.hpp"

#include "framework/core/constants.hpp"
#include "framework/core/error.hpp"
#include "framework/params/declare.hpp"
#include "framework/run/simulation.hpp"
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
  // sphere's 60-degree cap ends at -1.82%, +1.71%, 58.26 (README: Wall adhesion).
  add_choice(v, "continuation", "sphere", {"sphere", "tangent"},
             "How the images continue the liquid across a convex contact line (wall_images.hpp): tangent = the "
             "surface's tangent at the wall reflected (exact to second order), sphere = the sphere that meets the "
             "wall at its contact_angle there (exact for a drop at rest without gravity)");
  add_real(v, "first_layer_lift", 0.0, "",
           "Raise the plane the images are reflected across by this fraction of the first particle layer's mean "
           "lift off the wall (wall_images.hpp); 0: the wall's own plane", 0.0, 1.0);
  return v;
}

WallAdhesionModule::WallAdhesionModule(const Teuchos::ParameterList& p, Simulation&)
    : shear_(p.get<bool>("shear")),
      continuation_(p.get<std::string>("continuation") == "sphere" ? ContactLineContinuation::sphere
                                                                    : ContactLineContinuation::tangent),
      first_layer_lift_(p.get<double>("first_layer_lift")) {}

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
         first_layer_lift_});
  return out;
}

}  // namespace ispg
