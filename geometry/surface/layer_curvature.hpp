#pragma once
// The curvature of the layer of surface particles relative to a smooth surface: what a
// smoothed estimate (the colour function's level set, colour_curvature.hpp) cannot see.
// Each surface particle p has an offset d_p = (y_p - x_p) . n_p from its position x_p to
// the smooth surface point y_p along the outward normal n_p. Where the layer follows the
// smooth surface the offsets are all alike; a particle that stands out of the layer by
// eta has an offset smaller by eta than its neighbours'. For a height field eta over the
// tangent plane the weighted mean of the neighbours' heights is eta_p + lap eta <rho^2> / 4
// (<rho^2> the weights' mean squared tangential distance), and the curvature the bump
// adds (kappa = div n_out) is -lap eta, so
//   kappa'_p = 4 (dbar_p - d_p) / <rho^2>_p,   dbar_p the neighbours' weighted mean offset,
// weights (1 - (r / R)^2)^2 over the surface particles within R that face the same way.
// Why: a single particle pushed out of the surface feels no restoring pressure from a
// curvature smoothed over several spacings, and was measured to run away (a relaxing cube:
// a face particle's speed went from 0.045 to 0.67 in about ten steps, ~1.3x per step, while
// its curvature stayed at 3.13).
// Measured (surface_tension.layer_curvature, default 0; 10-per-edge cube, mu = 0.5,
// viscous_form weak_stress, shifting 10, colour support 8): at 0.1 the cube was round by
// t = 0.75 (radius spread of the level set C = 1/2 of a Wendland colour over 3 spacings,
// along 400 directions: 5.8% of R, against 4.4% for a lattice ball of the same
// volume and 29% without the term), then the deformation grew again and the run stopped at
// t = 1.98; at 0.2 it stopped at 1.14. On the 10-per-diameter static drop (weak_stress) it
// raised the spurious currents from Ca 1.1e-4 to 0.21; with the strong viscous form the drop
// blew up within 21 steps. At 0.1 and more an explicit term this stiff needs its own step
// limit or an implicit treatment.
// At 0.02 it holds what the smoothed curvature cannot: on tutorial 01 (11 per edge, 8 ms)
// without it a cluster of nine particles at the apex of the 120-degree cap rose steadily,
// from 0.17 spacings under the sphere fitted to the surface particles at 2 ms to 0.39 over it
// at 8 ms (the height error from -0.16% to +1.75% at a steady width), and the particles at
// the contact line stood 9.5 degrees steeper than the cap at 60 degrees (a foot). Continued
// from that 8 ms state with 0.02 the 120-degree height fell to +0.48% by 11 ms; from the start,
// with the walls' layer_settling 0.1 (walls_module.hpp: first layer), the caps end at h +0.56%,
// w +0.36%, 60.10 degrees and -0.26%, +0.66%, 119.38 (benchmarks/results/
// cap-11-per-edge-layer-curvature-and-settling-f3526f3.txt). At 150 degrees the term without
// the settling burst at 2.72 ms; with it the run reaches 8 ms (134.53 degrees). The kinetic
// energy then did not decay below about 2e-3 of its peak and grew after 9 ms (7.8e-3 at
// 14 ms at 120 degrees; 4.0e-2 at 16 per edge): the growth was the drops' spin about the
// pad's normal (spin_removal.hpp). With the spin removed, what the term leaves at 120
// degrees is 1.6e-3 to 1.9e-3 of the peak up to 12 ms (4.3e-4 continued without the term
// from 12 to 14 ms). A first-order low-pass of the term in time (tau 0.1 ms) made it worse:
// 5.6e-3 and h +0.79% at 4.9 ms against 2.2e-3 and +0.03%
// (benchmarks/results/cap-11-per-edge-spin-removal-3a4dcb8.txt).
//
// The mean above reads the Laplacian only where the neighbours surround the particle. Where
// they lie on one side (the layer ends at a wall: the contact line and the particles next to
// it), the weighted mean of the offsets is their slope times the neighbours' mean tangential
// position, first order in the spacing, and the term reads that slope as curvature. Measured
// on the 8 ms states of tutorial 01 (11 per edge): of the surface particles whose dbar - d
// exceeded 0.2 spacings (up to 0.85), 16 of 19 at 120 degrees, 11 of 15 at 90 and 30 of 55 at
// 60 were in the first layer on the pad. LayerCurvatureForm::slope_free fits
//   d_j - d_p = g . rho_j + c |rho_j|^2
// by weighted least squares (rho_j the tangential position, the weights above) and takes
// kappa' = 4 c: the same value for a surrounded particle whose offsets are a paraboloid, and
// the slope g taken out where the neighbourhood is one-sided. A particle whose neighbours do
// not fix g and c (fewer than three, or all on a line) gets 0. Measured on tutorial 01 (11 per
// edge, 8 ms; height, width, angle, kinetic energy over the last millisecond / its peak): 60
// degrees -0.75%, -0.22%, 59.74, 5.8e-4 (the mean form +0.51%, -0.18%, 60.34, 1.0e-3); 90
// degrees +1.74%, -2.35%, 92.35, 5.0e-4 (+0.85%, -1.52%, 91.36, 1.3e-3); 120 degrees +0.04%,
// +0.47%, 119.61, 1.1e-3 (-0.24%, +0.41%, 119.52, 1.35e-3). The mean's reading of the slope
// holds the 90-degree cap's base out, so the mean stays the default
// (benchmarks/results/cap-11-per-edge-layer-term-and-rest-816e3ac.txt).
//
// A limit. The layer term's flow keeps the caps of tutorial 01 from coming to rest (kinetic
// energy 1.3e-3 of its peak at 120 degrees, 11 per edge; 4.3e-4 continued without the term).
// Most of it comes from the few particles far out of their neighbours' mean offset (at 120
// degrees 19 beyond 0.2 spacings, 90 beyond 0.1, of about 500): the layer's end at the pad
// and particles that have just entered the surface set. Continued from the 8 ms state, holding
// |dbar - d| within 0.1 and 0.05 spacings took the kinetic energy to 8.7e-4 and 6.0e-4
// (benchmarks/results/cap-11-per-edge-layer-limit-*.txt has the runs from the start).
#include <vector>

#include "framework/core/types.hpp"

namespace ispg {

class Wall;

enum class LayerCurvatureForm {
  mean,       ///< 4 (dbar - d) / <rho^2>
  slope_free  ///< 4 c of the least-squares fit g . rho + c |rho|^2
};

/// Where the layer ends at a wall, its neighbourhood can be completed by the layer's mirror
/// image across the wall (the offsets continued evenly: the particles' layer meets the wall
/// as the level set does). Appends to the four arrays the image of every valid point nearer
/// than `radius` to one of `walls` (its nearest plane; a point may have images in several
/// walls), normals reflected, offsets and validity kept. Measured on tutorial 01 (11 per edge,
/// 8 ms): with the mean form 90 degrees h +1.47%, w -1.88%; with slope_free 90 degrees +0.88%,
/// -1.69%, 120 degrees -0.28%, +0.49%, and 60 degrees burst at 5.73 ms (off by default).
void append_layer_wall_images(std::vector<Vec3>& x, std::vector<Vec3>& normal, std::vector<double>& offset,
                              std::vector<char>& valid, const std::vector<const Wall*>& walls, double radius);

/// kappa' at points [0, num_evaluated) of x (all points serve as neighbours); points with
/// valid[p] == 0 get 0 and are nobody's neighbour. offset_limit > 0 (a length): kappa' is held
/// within +-4 offset_limit / <rho^2>, what a particle that far out of its neighbours' mean reads
/// (the header: a limit).
std::vector<double> layer_curvature(const std::vector<Vec3>& x, const std::vector<Vec3>& normal,
                                    const std::vector<double>& offset, const std::vector<char>& valid,
                                    int num_evaluated, double radius,
                                    LayerCurvatureForm form = LayerCurvatureForm::mean, double offset_limit = 0.0);

}  // namespace ispg
