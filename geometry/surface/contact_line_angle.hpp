#pragma once
// The contact angle a liquid's particles make with a wall where the free surface meets it
// (the local, "microscopic" angle, through the liquid), read from the free-surface particles
// just above each contact-line particle.
//
// Why: the colour curvature (colour_curvature.hpp) is smoothed over about eight spacings, so
// the wall images impose the static angle on the cap as a whole but not on the last one or
// two particle layers next to the wall. Measured on tutorial 01's 8 ms states (11 per edge),
// the angle read here from the particles stood 9 degrees steeper than the shape's at 60
// degrees (69.3 against 60.0), 99.5 at 90 (shape 93.3) and 102.7 at 150 (shape 136): a foot
// of particles at the contact line that the smoothed curvature cannot see and so does not
// move. On lattice-cut caps of volume 1 (the unit test) the same reading gives 59.5-61.3,
// 86.6-89.8, 112-124 and 138-142 degrees at 60, 90, 120 and 150, depending on where the
// lattice is cut (per particle the staircase scatters it by 3-10 degrees).
//
// How, at a contact-line particle p with the wall's fluid-side normal n_w: t is p's outward
// surface normal projected on the wall (the direction along the wall out of the liquid) and
// e = n_w x t runs along the contact line. Every free-surface particle q whose offset
// D = x_q - x_p has a height a = D . n_w between min_height and max_height spacings, lies
// within line_width spacings of p along e (c = D . e) and faces outwards (n_q . t > 0) gives
// a chord of the meridian through p at the angle phi_q = atan2(a, D . t) from t. A meridian
// of curvature k_m turns by k_m per unit length (dphi/ds = k_m on a convex drop), so its
// tangent at p is phi_q - k_m |D| / 2, and at the wall, an arc s_p = (d_p + h cos(theta) / 2)
// / sin(theta) below (d_p is p's distance from the wall; the particles' centres lie half a
// spacing inside the surface along its normal), phi_w = mean(phi_q - k_m |D| / 2) - k_m s_p,
// the chords weighted (1 - (c / line_width)^2)^2. The angle through the liquid is
// theta = pi - phi_w. k_m is the mean curvature's half (exact on a sphere, the shape a
// drop at rest without gravity takes).
//
// The angles are then averaged over the contact-line particles within line_width of each
// other (the staircase of a particle lattice scatters single readings by several degrees).
#include <vector>

#include "framework/core/types.hpp"

namespace ispg {

struct ContactLinePoint {
  int point = 0;            ///< index into the surface points
  Vec3 wall_normal;         ///< the wall's unit normal, towards the liquid
  double wall_distance = 0; ///< the particle's distance from the wall
  double mean_curvature = 0;///< kappa there (the meridian's curvature is taken as kappa / 2)
};

struct ContactLineAngleSettings {
  double spacing = 0;       ///< the particle spacing h
  double min_height = 0.5;  ///< in spacings above the contact-line particle
  double max_height = 3.5;
  double line_width = 2.0;  ///< in spacings along the contact line
};

/// The angle (radians, through the liquid) at each contact-line point, averaged along the
/// line; a point with no chord to read gets its neighbours' mean, or NaN with none.
/// `position` and `outward` are every free-surface point (own and ghost).
std::vector<double> contact_line_angles(const std::vector<Vec3>& position, const std::vector<Vec3>& outward,
                                        const std::vector<ContactLinePoint>& line,
                                        const ContactLineAngleSettings& settings);

}  // namespace ispg
