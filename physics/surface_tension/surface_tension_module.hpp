#pragma once
// Module "surface_tension": the curvature pressure of paper Eq. 10-12 on the free surface,
//   p_fs = p_air + gamma kappa,   kappa = -div n_in  (surface_curvature.hpp: kappa = 2/R on a drop),
// added in the Boundary stage to the flow module's surface_pressure at every free-surface
// particle, which the pressure equation then imposes as its Dirichlet value (Eq. 25).
// gamma is the material's surface_tension (the paper's SURFTEN).
//
// Curvature comes from a pluggable estimator (`estimator`): "jet", CGAL jet fits of the
// free-surface particles (geometry/surface/jet_curvature.hpp), or "colour", the level set
// of the particles' colour function (geometry/surface/colour_curvature.hpp), with radii
// given in particle spacings (of `reference_spacing` if set, so that they stay fixed lengths
// under refinement; curvature_lengths.hpp). The defaults are the settings measured best in
// verification.curvature and verification.static_drop: colour (jet is better on jittered
// surface points, 1.2-1.7% at 20 per diameter, but a drop cut from a lattice starts as a
// staircase, on which jet errs by 12-150% and colour by 2-10%).
// The free-surface detection's normals orient the fits.
//
// Step-size limit (max_time_step): surface tension enters explicitly (p_fs of the current
// configuration), so capillary waves limit the step to dt <= sqrt(rho h^3 / (2 pi gamma)).
// Speed scale (particle_speed_scale): the phase speed sqrt(gamma k / rho) of the shortest
// capillary wave the particles resolve, wavelength 2h (k = pi / h), sqrt(pi gamma / (rho h)).
// A particle faster than that moves as no capillary flow of the particles' own scale does.
//
// Parallel runs are refused for now: a fit would see only the particles of its own rank and
// of the ghost layer (as wide as the neighbour search, a few spacings), while the colour
// support and the averaging reach 8 and 5 spacings (measured: 2 ranks gave a mean curvature
// of 4.72 against 4.02 on one on the static drop). A wider halo for this module is the fix.
#include <Teuchos_ParameterList.hpp>

#include <memory>

#include "framework/modules/module.hpp"
#include "framework/particles/particle_set.hpp"
#include "geometry/surface/layer_curvature.hpp"
#include "geometry/surface/surface_curvature.hpp"
#include "physics/incompressible/flow_fields.hpp"
#include "physics/surface_tension/curvature_lengths.hpp"

namespace ispg {

class WallAdhesionModule;

class SurfaceTensionModule : public Module {
 public:
  static Teuchos::ParameterList valid_parameters();
  SurfaceTensionModule(const Teuchos::ParameterList& params, Simulation& sim);
  ~SurfaceTensionModule() override;

  std::vector<Stage> stages() const override { return {Stage::Boundary}; }
  void initialise(Simulation& sim) override;
  void run(Stage stage, Simulation& sim) override;
  double max_time_step(const Simulation& sim) const override;
  double particle_speed_scale(const Simulation& sim) const override;
  void add_metrics(const Simulation& sim, Metrics& metrics) const override;

 private:
  /// The smallest particle spacing over all ranks (collective): the shortest capillary wave.
  static double smallest_spacing(const Simulation& sim);
  double fit_radius_, smoothing_radius_, averaging_radius_;  ///< in spacings
  int degree_;
  bool colour_;            ///< estimator: colour
  double colour_support_;  ///< in spacings
  bool diffusion_correction_;
  bool diffusion_low_pass_;  ///< diffusion_correction_form: low_pass
  double layer_curvature_;
  LayerCurvatureForm layer_form_;
  bool layer_wall_images_;  ///< layer_curvature_wall_images
  /// Radius of the layer curvature's neighbourhood, in spacings (layer_curvature_radius): at
  /// 2.1 the nearest and the diagonal neighbours of a lattice face (h, sqrt(2) h) weigh in,
  /// the next ones (2 h) barely.
  double layer_radius_;
  double layer_limit_;  ///< layer_curvature_limit, in spacings
  CurvatureLengths lengths_;  ///< the radii's lengths and the layer weight at a spacing
  FlowFields fields_;
  ScalarFieldId curvature_;
  const WallAdhesionModule* adhesion_ = nullptr;  ///< the contact angles' walls, if the case has them
  long long surface_points_ = 0;
  long long failed_points_ = 0;
  double mean_curvature_ = 0.0;
};

}  // namespace ispg
