#pragma once
// Curvature estimator "colour": the liquid as a smoothed indicator (colour) function
//   C(x) = sum_J V_J W(x - x_J, a)
// over all its particles (W integrates to one, so C is about 1 inside and 0 outside), and
// the free surface as its level set C = 1/2. For each free-surface particle:
//  1. the point x_s of the level set along the particle's normal, by Newton steps on C
//     (the particles lie inside the liquid's boundary, about half a spacing for
//     cell-centred particles: the level set is the boundary of the particles' volume,
//     where the drop's radius is, not the layer of particle centres); every pass starts
//     from the particles. (The point reached depends a little on where the search starts:
//     it follows the gradient. Starting the second pass, that of wall_images.hpp's curved
//     contact lines, from the first pass's points saves Newton steps, but on the lattice
//     cap of test_wall_images at 60 degrees it took the bias within three spacings of the
//     wall from +0.89% to +0.64%, and tutorial 01 at 8 ms from h +0.51%, w +0.71%, 59.90
//     degrees to +1.15%, +0.85%, 60.15 at 60 degrees and from +1.74%, +0.61%, 120.97 to
//     +2.02%, +0.55%, 121.25 at 120.);
//  2. kappa = div n_out at x_s, n_out = -grad C / |grad C|:
//       kappa = -(|g|^2 tr H - g^T H g) / |g|^3,   g = grad C,  H = Hess C,
//     corrected for the smoothing's shrinkage of convex bodies (colour_curvature.cpp);
//  3. (averaging_radius > 0) the average over the free-surface particles within that
//     radius, weight (1 - (r / R)^2)^2, as in jet_curvature.hpp;
//  4. (diffusion_correction) the first-order undoing of what steps 1-3 do to variations of
//     kappa along the surface: the level set of a smoothed indicator is the surface after
//     mean-curvature flow over T = M2 / (2 W2) (the threshold-dynamics view of Merriman,
//     Bence and Osher), which adds T Lap_s kappa to its curvature; the average adds m / 4
//     Lap_s kappa;
//  5. (layer_weight > 0) plus layer_weight times the curvature of the layer of surface
//     particles relative to the level set (layer_curvature.hpp): the particle-scale part
//     that steps 1-3 smooth away.
// A cut lattice's staircase has facets as wide as sqrt(2 R h) (R the radius of curvature):
// fits of the surface particles' positions see them as flat; the colour function over a
// support wider than the spacing smooths the staircase out with the volume it stands for.
// The idea is that of continuum-surface-force curvature (Brackbill et al. 1992) on a level
// set of the particles' colour.
#include <memory>

#include "framework/kernels/kernel.hpp"
#include "geometry/surface/curvature_averaging.hpp"
#include "geometry/surface/layer_curvature.hpp"
#include "geometry/surface/surface_curvature.hpp"

namespace ispg {

struct ColourCurvatureSettings {
  std::string kernel = "wendland_c2";  ///< a kernel name of framework/kernels (C2 at least)
  double support_radius = 0.0;          ///< > 0, a length: the colour function's support a
  double averaging_radius = 0.0;        ///< 0: no averaging
  bool shrinkage_correction = true;     ///< first-order correction of the smoothing's shrinkage
  /// > 0: a second pass with the support curvature_scale * sqrt(spacing * R) at each point,
  /// R = 2 / |kappa| of the first pass (averaged), within [support_radius, max_support_radius].
  double curvature_scale = 0.0;
  double spacing = 0.0;
  double max_support_radius = 0.0;
  /// Undo the attenuation of curvature variations by the colour smoothing and the averaging
  /// (undo_curvature_diffusion in curvature_averaging.hpp); needs averaging_radius > 0.
  bool diffusion_correction = false;
  /// Where the correction's surface Laplacian comes from (curvature_averaging.hpp).
  DiffusionUndo diffusion_form = DiffusionUndo::Unsharp;
  /// > 0: add this fraction of the surface-particle layer's own curvature relative to the
  /// level set (layer_curvature.hpp), over layer_radius (a length), to the result.
  double layer_weight = 0.0;
  double layer_radius = 0.0;
  LayerCurvatureForm layer_form = LayerCurvatureForm::mean;  ///< layer_curvature.hpp
  /// The layer's neighbourhoods completed by its mirror images across the wetting walls
  /// (layer_curvature.hpp: append_layer_wall_images).
  bool layer_wall_images = false;
  /// > 0, a length: the layer term held within what a particle this far out of its
  /// neighbours' mean offset reads (layer_curvature.hpp: a limit); 0: no limit.
  double layer_offset_limit = 0.0;
  /// A point where C is below this (well outside the level set: a particle ahead of the
  /// body, narrower than the support) gets no estimate of its own; the averaging gives it
  /// its neighbours' (colour_curvature.cpp). 0: off.
  double protrusion_colour = 0.25;
  /// With wetting walls: a second pass whose images follow the contact lines' curvature
  /// (wall_images.hpp); off, the shear of the first pass stands.
  bool curved_contact_lines = true;
};

class ColourCurvature : public CurvatureEstimator {
 public:
  /// Throws ispg::InputError for a non-positive support radius or a kernel that is not C2.
  explicit ColourCurvature(ColourCurvatureSettings settings);
  ~ColourCurvature() override;
  std::string name() const override { return "colour"; }
  /// Needs points.volume_position / volume (throws ispg::Error when they are empty).
  SurfaceCurvature estimate(const SurfacePoints& points) const override;

 private:
  ColourCurvatureSettings settings_;
  std::unique_ptr<Kernel> kernel_;
  double shrinkage_ = 0.0;  ///< M2 / (W2 a^2) of the kernel's central plane
};

}  // namespace ispg
