#pragma once
// The lengths of the curvature estimators' radii and the layer term's weight at a spacing h.
// The module's radii (colour_support, averaging_radius, fit_radius, smoothing_radius) are given
// in spacings: of the particles' own, or of `reference_spacing` when it is set, so that a finer
// lattice samples the same smoothing more densely instead of shrinking it.
//
// Why a reference: the curvature's particle-scale scatter is about the same in spacings, so
// with the radii in the particles' own spacing it grows against 1 / R as the lattice refines
// (the lattice caps of test_wall_images at 90 degrees, supports 8 and 5 spacings: mean error
// away from the wall 0.8% at 11 per edge, 1.9% at 16; 0.7% at 16 with the same lengths).
//
// The layer term (layer_curvature.hpp: 4 (dbar - d) / <rho^2>) reads the curvature of a bump a
// given fraction of a spacing high as growing like 1 / h; `layer_curvature_scaling: spacing`
// makes its weight go with h / reference_spacing so that its pressure on such a bump stays what
// it is at the reference. Its neighbourhood stays in the particles' own spacing either way.
// What each choice did on tutorial 01 at 16 per edge:
// benchmarks/results/cap-16-per-edge-reference-spacing-aa03667.txt.
//
// Between the two (`radius_scaling: square_root`, with a reference): the radii count spacings of
// sqrt(h * reference_spacing), so they shrink as sqrt(h) and hold a number of spacings growing as
// 1 / sqrt(h): the support goes to zero while it samples ever more particles, which is what a
// kernel estimate needs to converge to the surface's own curvature. Why not fixed lengths all the
// way: the estimator then cannot see a mode much shorter than its support at any resolution, and
// such a mode has no capillary pressure. Measured on tutorial 01 at 21 per edge, 90 degrees (the
// case's fixed lengths, support 15.3 of its spacings): at t = 3.0-3.9 ms the surface particles stood
// under the cap's sphere in bands about 30 degrees of polar angle apart, their depths ranging over
// 0.7-0.95 spacings (0.25 at 11 per edge) while the estimator read the bands' curvature within 4%,
// and the run burst at step 2157 at a particle under the surface; restarted at step 2100 with the
// radii in its own spacings the range fell to 0.28 spacings by step 2363 and the run went on
// (through two speed spikes that decayed); with square_root it burst at step 2209 in the first
// layer on the pad, the wall rows' burst of pressure_poisson.hpp
// (benchmarks/results/cap-21-per-edge-90-radii-e956c36.txt). Off by default (length): which
// radii a resolution study takes is still being measured.
#include <cmath>

namespace ispg {

struct CurvatureLengths {
  double reference_spacing = 0.0;   ///< a length; 0 = the particles' own spacing
  bool layer_weight_scaled = false;  ///< layer_curvature_scaling: spacing (needs a reference)
  bool square_root = false;          ///< radius_scaling: square_root (needs a reference)

  /// The spacing the radii are counted in at particle spacing h.
  double unit(double h) const {
    if (!(reference_spacing > 0)) return h;
    return square_root ? std::sqrt(h * reference_spacing) : reference_spacing;
  }
  /// A radius of `spacings` spacings, as a length.
  double length(double spacings, double h) const { return spacings * unit(h); }
  /// The layer term's weight at spacing h for the option's value `weight`.
  double layer_weight(double weight, double h) const {
    return layer_weight_scaled && reference_spacing > 0 ? weight * (h / reference_spacing) : weight;
  }
};

}  // namespace ispg
