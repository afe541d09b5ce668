#pragma once
// The liquid's continuation behind a wetting wall, as images of its particles, so that the
// colour function of colour_curvature.hpp sees a wall as more liquid and not as gas, and its
// level set meets the wall at the static contact angle theta (paper Eq. 13:
// n = n_w cos(theta) + t_w sin(theta), n the outward surface normal, n_w the wall normal into
// the fluid, t_w the direction along the wall away from the liquid).
//
// Why images. Without them the colour falls to 1/2 along the wetted wall too: the level set
// rounds off over one colour support at every contact line, its curvature there is that of
// a rounded edge, and the pressure it gives pushes the liquid off the wall. A plain mirror
// image across the wall's tangent plane continues the liquid symmetrically: its level set
// meets the wall at 90 degrees. For any other angle the image of a particle at distance d
// from the wall is also moved along the wall by 2 d cot(theta) t_w: then a liquid wedge
// whose surface meets the wall at theta continues as the same plane (its distance to the
// surface plane is kept: (x' - x_c) sin(theta) - d cos(theta) = (x - x_c) sin(theta) +
// d cos(theta) gives x' = x + 2 d cot(theta)), and the level set crosses the wall without a
// kink exactly when the liquid's own contact angle is theta. Where the liquid's angle is
// larger, the continued surface has a concave kink at the wall; the colour curvature there
// is lower, so is the surface pressure, and liquid flows towards the contact line until the
// angle is theta (and the other way round for a smaller angle). This is Eq. 13 applied
// through the colour function instead of a normal field.
//
// The map (reflection plus a shear along the wall) has unit Jacobian, so the images carry
// the particles' volumes unchanged and the image liquid is as dense as the liquid. The shear
// direction t_w is that of the evaluated surface point (the part of its outward normal along
// the wall), one direction per point: each surface point sees its own locally continued
// liquid. Where that part is short (a point whose normal is nearly the wall's, far from any
// contact line) the shear fades out with it (kMinAlongWall), which is harmless there.
// The shear continues a straight contact line exactly; along a curved one (a cap's circle of
// radius r_b) it would shift the circles of the image instead of widening them, and the
// level set near the wall would keep a bias of the order of a cot(theta) / r_b (measured on
// a lattice cap of volume 1 at 60 degrees, support 8 spacings of 0.0909: +12% within three
// spacings of the wall). So, given the curvature k of the surface's section parallel to the
// wall at the point (from a first pass), the images move radially about that section's
// centre of curvature instead: r -> r + 2 d cot(theta) (sign(k) for a concave line), with
// their volumes times r'/r, the Jacobian that keeps the image liquid as dense; where the
// map widens a particle's cell to an arc longer than a spacing (near the centre), its image
// is that many images along the arc (wall_images.cpp says why).
//
// Sphere continuation (ContactLineContinuation::sphere). The radial move by 2 d cot(theta)
// continues the surface's section r(d) (d the height above the wall) as r(-d) only to
// second order: r(d) = r_b - d cot(theta) - c2 d^2 - c3 d^3 ... goes to r_b + d cot(theta)
// - c2 d^2 - c3 d^3, where the surface's own continuation has + c3 d^3. A colour support of
// 8 spacings reaches images up to half a cap's height behind the wall, where that matters:
// on a lattice cap of volume 1 at 60 degrees (11 per edge), 0.45 behind the wall the
// images' surface is 0.10 inside the sphere's, and the curvature within three spacings of
// the wall came out 6.9% high (120 degrees: 3.5% low). Drops on a wall without gravity
// come to rest as spherical caps, so the sphere option moves each image by the sphere's
// own widening instead: the sphere that meets the wall at theta on the contact line of
// radius r_b = 1 / k + d_y cot(theta) (k the lateral curvature at the point, d_y its height)
// has radius R = r_b / sin(theta), centre height z_c = -R cos(theta), section radius r_s(z)
// = sqrt(R^2 - (z - z_c)^2), and the image of a particle at height d moves by r_s(-d) -
// r_s(d) (the same to second order; where the sphere does not reach a depth, or the
// contact line is concave, the tangent move stands). Measured on the same lattice caps
// (tests/unit/test_wall_images.cpp, mean curvature bias within three spacings of the wall,
// tangent against sphere): 60 degrees +6.90% / +0.94%, 90 -0.24% / -0.24% (the two
// coincide), 120 -3.52% / -1.76%, 150 -3.44% / -3.05%.
// Far from the imposed angle (WettingWall::sphere_blend). The sphere is the one through
// r_b = 1 / k + d_y cot(theta): where the liquid is much steeper than theta, r_b of a point
// well above the wall lies far outside the liquid's own contact line, and the images of the
// particles above that sphere's top take the tangent move. On lattice caps with the images
// at another angle (test_wall_images, the curvature within three spacings of the wall over
// the rest's; 11 per edge) the sphere then draws the liquid towards a 30-degree contact line
// only weakly from 90 and 60 degrees (0.937, 0.916) and the wrong way from 75 (1.031); the
// tangent draws it at all three (0.788, 0.762, 0.740). The blend takes the angle of the
// point's own sphere at the wall (centred on the normal's line at 1 / (k sin alpha), alpha
// the normal's angle to the wall's) and moves the images by w sphere + (1 - w) tangent,
// w = 1 - |theta_own - theta| / blend, at least 0. With 30 degrees: 0.802, 0.818, 0.825
// from 90, 60, 75, and the same caps at their own angles (mean error within three spacings
// of the wall, 60 / 90 / 120 / 150 degrees) 1.89 / 1.03 / 1.85 / 3.09% at 11 per edge against
// 1.80 / 1.03 / 1.76 / 3.05% without, 1.43 / 0.73 / 2.18 / 3.83% at 16 against 1.14 / 0.73 /
// 2.11 / 3.79% (blend 10: 2.09 / 1.03 / 2.04 / 3.18% at 11 per edge; 45: 1.86 / 1.03 / 1.82
// / 3.08%, with the drive from 75 to 30 degrees down to 0.893).
// Sphere disc (ContactLineContinuation::sphere_disc). Below a wall the sphere of an angle
// under 90 degrees widens (r_s(-d) > r_s(d)), and moving each particle of the section at
// height d outwards by r_s(-d) - r_s(d) images that section as an annulus whose hole has the
// radius of the move: on the 30-degree lattice cap, 0.73 at depth 0.2 and 1.2 at 0.3, nearly
// under the contact line (r_b = 1.32), so a contact-line point sees a thin ring of liquid
// behind the wall where the sphere has a whole disc. sphere_disc scales the section instead,
// r -> r r_s(-d) / r_s(d), the particle's cell to lambda times its side as n x n images
// (n = ceil(lambda), at most 8), the volume times lambda^2: the image of the section is the
// whole disc (angles of 90 degrees and more: as sphere; no blend: the blend keeps sphere).
// On the lattice caps of test_wall_images (11 per edge; curvature within three spacings of
// the wall over the rest's, sphere / sphere_disc): at the caps' own angles 30 0.778 / 1.077,
// 40 1.155 / 1.044, 45 1.079 / 0.989, 60 0.989 / 0.922 (bias near the wall +0.9% / -6.7%),
// 90 and 120 the same; with images at 30 degrees on caps at 90, 75, 60, 55, 45, 40 degrees
// 0.937 / 0.640, 1.031 / 0.615, 0.916 / 0.700, 0.909 / 0.760, 1.067 / 0.890, 1.112 / 0.904:
// the sphere draws the liquid towards 30 degrees only down to about 50 degrees (and the wrong
// way from 75), the disc all the way down to 40. In tutorial 01 (8 ms) the 30-degree cap came
// to 48.8 degrees (sphere blended over 30: 56.0), but the 60-degree cap to 57.5 (sphere
// 59.9): not the default (benchmarks/results/cap-11-per-edge-sphere-disc-*.txt).
// Sphere ball (ContactLineContinuation::sphere_ball). The particles' images reach only as deep
// behind the wall as the liquid stands above it, while the sphere they continue goes on: a
// 30-degree cap is 0.36 high and a contact-line point's support reaches 0.73 behind the pad.
// sphere_ball keeps the sphere's images and adds, below the deepest of them (the deepest
// particle's height plus half its spacing), the sphere's ball itself as the nodes of a lattice
// of the first layer's mean spacing (the wall's own axes, layers half a spacing apart from
// the plane), each node's volume spacing^3 times min(1, max(0, 1/2 + (R - |x - c|) / spacing))
// so that the ball's boundary is no staircase. The ball is the one that meets the wall at
// theta on the contact line of the point's own sphere (centred on its normal's line at
// 1 / (k sin alpha), as the blend's): its size matters directly, unlike the images' move, and
// r_b = 1 / k + d cot(theta) above is only the tangent extrapolation (a lattice ball below a
// 90-degree cap 3% too small or large reads +4.8% or -4.9% near the wall). Where the liquid is
// as high as the support is deep (90 degrees and up on the tutorial's cube) nothing is added.
// On the lattice caps of test_wall_images (11 per edge, near-wall bias, sphere / sphere_ball):
// 30 degrees -5.2% / +2.2%, 35 +32.9% / +4.2%, 45 +11.1% / +5.6%, 60 +0.9% / +0.4%; at 16 per
// edge 30 (the sphere fails: -1430%) / +3.8%, 35 +42.4% / +0.6%, 45 +14.8% / +10.1%, 60 +1.1% /
// +0.5%. With the ball of 30 degrees on caps at 60, 55, 45, 40, 35 degrees: 0.901, 0.895,
// 0.953, 0.968, 0.835 (the sphere: 0.916, 0.909, 1.067, 1.112, 1.133, the last three the wrong
// way); from 75 and 90 degrees as the sphere (1.031, 0.937: the ball lies within the images'
// depth there; sphere_blend is what draws those).
// First-layer lift (WettingWall::first_layer_lift). The walls keep particles at least half a
// spacing off them, so in a run the first layer floats above the h/2 of a lattice: 0.57-0.60 h
// on average in tutorial 01's caps at 8-20 ms, the next layers at 1.49-1.55 h and 2.46-2.48
// h. Reflected across the wall's plane, the images then leave a gap of twice the lift
// between the liquid and its continuation, which the colour reads as a neck at the wall:
// on the lattice caps of test_wall_images with the first layer raised by 0.1 h (the second
// by 0.05 h), the curvature within three spacings of the wall at 60 degrees fell from
// -1.2% to -5.4% against the rest of the cap, so the liquid is drawn towards the contact
// line (at 120 degrees, where the wetted disc is narrower, from -0.5% to 0.0%). Raising the
// reflection plane by the layer's mean lift (the mean of d - s/2 over the particles within
// their own spacing s = V^(1/3) of the wall, at most the smallest such d) closes the gap.
// Walls are taken through their tangent plane at the point's closest wall point: exact for
// planes, first order near curved walls and box edges.
#include <vector>

#include "framework/core/types.hpp"
#include "geometry/walls/wall.hpp"

namespace ispg {

class Kernel;

/// How the images continue the liquid across a curved contact line (the header says why).
enum class ContactLineContinuation {
  tangent,  ///< r -> r + 2 d cot(theta): the surface's tangent at the wall, reflected
  sphere,   ///< r -> r + r_s(-d) - r_s(d): the sphere through the contact line at theta
  /// r -> r r_s(-d) / r_s(d) where the sphere widens below the wall: the whole section at
  /// depth d, not an annulus (the header: sphere disc)
  sphere_disc,
  /// sphere, plus the sphere's ball as lattice nodes below the deepest image (the header:
  /// sphere ball)
  sphere_ball,
};

/// A wall the liquid wets at a static contact angle.
struct WettingWall {
  const Wall* wall = nullptr;
  double contact_angle = 0.0;  ///< radians, through the liquid, in (0, pi)
  ContactLineContinuation continuation = ContactLineContinuation::sphere;  ///< as wall_adhesion's default
  /// The fraction of the first layer's lift the reflection plane is raised by (the
  /// header: first-layer lift); 0 reflects across the wall's own plane.
  double first_layer_lift = 0.0;
  /// Radians; > 0: the sphere continuation gives way to the tangent one linearly as the
  /// angle of the point's own sphere at the wall departs from contact_angle by up to this
  /// (the header: far from the imposed angle); 0: the sphere wherever it reaches.
  double sphere_blend = 0.0;
};

/// The colour function and its derivatives at one point.
struct ColourSample {
  double value = 0;
  Vec3 gradient = Vec3::Zero();
  Mat3 hessian = Mat3::Zero();
};

class WallImages {
 public:
  /// Below this length of the along-wall part of a point's normal the shear fades out.
  static constexpr double kMinAlongWall = 0.05;

  /// `liquid` and `volume`: every liquid particle (kept by reference: they must outlive this
  /// object); `reach`: the largest support the colour will be evaluated with (a length);
  /// only the particles within it of a wall can have images within it of the liquid.
  WallImages(std::vector<WettingWall> walls, const std::vector<Vec3>& liquid, const std::vector<double>& volume,
             double reach);

  bool empty() const { return walls_.empty(); }

  /// Adds to `c` the images' colour at y for the surface point whose outward direction is
  /// `outward`, kernel W with support radius `support` (<= reach), derivatives up to `order`.
  /// `lateral_curvature`: the curvature of the surface's section parallel to the wall at the
  /// point (lateral_curvature() below); 0 continues the liquid by the shear alone.
  void add_colour(const Vec3& y, const Vec3& outward, double lateral_curvature, const Kernel& kernel,
                  double support, int order, ColourSample& c) const;

  /// The curvature k of the surface's section by the plane parallel to the nearest wetting
  /// wall within `support` of y (0 if none), from the colour's gradient g and Hessian H on
  /// the level set: the normal curvature along e = n_w x n is -e.H.e / |g|, and Meusnier's
  /// theorem divides it by the along-wall part of n. At most 1 / support in size.
  double lateral_curvature(const Vec3& y, const ColourSample& c, double support) const;

 private:
  std::vector<WettingWall> walls_;
  std::vector<double> cot_;                ///< cot(theta) per wall
  std::vector<double> lift_;               ///< the first layer's lift per wall (a length)
  std::vector<std::vector<int>> near_;     ///< per wall, the liquid particles within reach of it
  const std::vector<Vec3>& liquid_;
  const std::vector<double>& volume_;
  std::vector<double> spacing_;  ///< V^(1/3) per liquid particle
  std::vector<double> ball_spacing_;  ///< per wall, the lattice spacing of sphere_ball (the first layer's mean)
  std::vector<double> image_depth_;   ///< per wall, how deep the particles' images reach behind it

  /// sphere_ball: the colour at y of the ball of radius R centred z_c along the wall's normal
  /// from `centre` (in the raised plane of q), sampled by lattice nodes deeper than `below`
  /// behind the plane.
  void add_ball_colour(const Vec3& y, const WallPointQuery& q, const Vec3& centre, double R, double z_c,
                       const Kernel& kernel, double support, int order, double spacing, double below,
                       ColourSample& c) const;
};

}  // namespace ispg
