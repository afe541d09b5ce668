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
namespace ispg {

struct CurvatureLengths {
  double reference_spacing = 0.0;   ///< a length; 0 = the particles' own spacing
  bool layer_weight_scaled = false;  ///< layer_curvature_scaling: spacing (needs a reference)

  /// The spacing the radii are counted in at particle spacing h.
  double unit(double h) const { return reference_spacing > 0 ? reference_spacing : h; }
  /// A radius of `spacings` spacings, as a length.
  double length(double spacings, double h) const { return spacings * unit(h); }
  /// The layer term's weight at spacing h for the option's value `weight`.
  double layer_weight(double weight, double h) const {
    return layer_weight_scaled && reference_spacing > 0 ? weight * (h / reference_spacing) : weight;
  }
};

}  // namespace ispg
