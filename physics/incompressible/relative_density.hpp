#pragma once
// The particles' kernel number density relative to that of a uniform lattice: the measure
// of how much space the particles fill, which the divergence-free projection of Eq. 24
// does not keep. Eq. 24 makes the velocity's discrete divergence vanish, not the particle
// spacing constant: the collocation errors of each step move the particles apart or
// together, and nothing brings them back. Measured on the 60-degree cap of tutorial 01
// (11 per edge): the interior density fell to 0.97 of the lattice's in 82 steps and to
// 0.88 by step 300, where it stayed; the drop then filled 10% more space than its
// particles' volume, and its height and width were 2% too large.
//
//   rho_I = sum_J V_J W(x_I - x_J; R_I) / sum_m h_I^3 W(m h_I; R_I)      R_I = f h_I
//
// W is the normalised Wendland C2 kernel (the free-surface detection's, radius f = 2.1
// spacings), the denominator the same sum over an infinite cubic lattice of the particle's
// own spacing (so rho = 1 on the lattice the scenes start from). The part of the support
// beyond each wall plane is added back as if the fluid's mirror image filled it
// (filled_fraction_beyond_plane; at an inner corner the overlap of two walls is counted
// twice). Near the free surface rho falls because the support reaches into the gas; for a
// particle one spacing below a flat surface layer that costs about 1e-3 with f = 2.1.
//
// The module's density_relaxation (beta) asks the interior rows of Eq. 24 for
// div v = beta (rho - 1) / dt. Measured with beta = 0.05 (off by default: only the cap at
// 16 per edge improved; the dam break and the oscillating drop got worse):
//  - tutorial 01 at 60 degrees: the interior held at rho = 0.999 and the level-set volume
//    error went from +4.9% to -2.2%, but the layer on the pad (Neumann rows, no target)
//    stayed 7% spread, the contact angle of the shape went from 60.2 to 62.1 degrees, and
//    height and width from +2.2%, +1.8% to +2.4%, -1.8% (beta 0.2: +2.7%, -2.1%, 62.4);
//    at 16 per edge it brought the cap from -2.5%, +5.8%, 56.0 degrees (the particles
//    filling 8.6% more space) to -1.15%, +0.72%, 59.1 degrees (+0.08%);
//  - at 120 degrees: +0.4%, +2.5% to +0.0%, +2.1% (angle 120.5);
//  - dam break, 10 across a: the interior density stays at 1.00 without it until the
//    surge is under way (T = 1.9); with it the front ran further ahead (+19.5% against
//    +14.2% at T = 1.19) and the run stopped at T = 1.95 instead of 2.39;
//  - oscillating drop, 20 per diameter: decay time -21.7% against Lamb (-14.0% without);
//    without the shift it reached t = 1.5 (t = 1.33 without either) at -5.4%.
#include <vector>

#include "framework/neighbours/neighbour_list.hpp"

namespace ispg {

class ParticleSet;
class WallSet;

/// sum_m W(m; f) over the integer lattice points m, the kernel of radius f (in spacings)
/// normalised over the ball: the lattice density of a unit spacing and unit volumes.
double lattice_number_density(double support_factor);

/// rho_I of the header for the owned particles; `neighbours` must reach support_factor h_I
/// over the local (owned and ghost) particles, whose volumes and spacings must be current.
/// walls may be null.
std::vector<double> relative_density(const ParticleSet& particles, const NeighbourList& neighbours,
                                     const WallSet* walls, double support_factor);

}  // namespace ispg
