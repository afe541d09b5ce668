#pragma once
// Continuity rows for wall particles, from mirror images of their neighbours (the module's
// `wall_rows: mirror_continuity`; the default `neumann` keeps the paper's Eq. 26).
//
// Why. The paper gives a wall particle the Neumann row n_w . grad phi = (rho / dt) n_w . v*
// (Eq. 26): it holds the wall's normal velocity but no continuity equation, so nothing
// keeps the wall layer's spacing. Measured: on the dam break (10 across a) the left-wall
// layer bunched to gaps of 0.1-0.8 h before the run burst there; on a drop spreading on a
// pad (11 per edge, 60 degrees) the pad layer stayed 7% spread while the interior density
// was held to 1 by density relaxation.
//
// What. The fluid is continued behind every wall plane within the particle's support by
// the mirror images of its neighbours (x' = x - 2 d n, d = (x - c) . n the node's distance
// from the plane, and the images of the images across two or three mutually perpendicular
// planes at an edge or corner), with their supports. The images carry the Taylor
// continuation of the fields across the wall, so that the MLS operators on the completed
// support see smooth fields:
//  - phi' = phi_J - 2 d (rho / dt) n . v*_I: the continuation of a phi whose normal
//    derivative is Eq. 26's, n . grad phi = (rho / dt) n . v*, with v* that of the wall
//    particle I itself, as in its Eq. 26 row (a linear field exactly). Each node's own v*
//    is not the wall's (in the dam break a node three spacings up moves towards the floor
//    with the flow): with it the dam break (10 across a, A = 3) stopped at T = 1.20 against
//    1.99, its interior density rising to 1.06 (1.01), and tutorial 01 at 60 degrees burst at
//    t = 3.3 ms;
//  - v*' = v*_J + 2 sum n n^T (v*_I - v*_J): the tangential part continued evenly (free
//    slip), the normal part oddly about the wall particle's own n . v*_I, the wall value
//    of the same Eq. 26 (a normal velocity linear across the wall exactly). A plain copy
//    v*' = v*_J continues the normal part evenly: in a stagnation flow towards the wall
//    (n . v linear in the distance) it puts a kink at the wall, and the divergence there
//    loses about half of d(n . v)/dn. (With the copy the dam break above reached T = 1.99,
//    with the odd continuation 1.65: single runs, whose end the dam break leaves to chance,
//    README.)
// On the completed support the particle gets the interior row of Eq. 24,
//   (dt / rho) lap phi^h(x_I) = div v*^h(x_I) [- dt tr(L* L*)],
// each image's shape function adding to the coefficient of the node it is the image of,
// and its Neumann shift moving to the right-hand side. So the wall particle holds both
// the continuity equation and, through its images, the wall condition of Eq. 26.
//
// An even continuation (phi' = phi_J, v' reflected: the mirror particles of SPH, Cummins &
// Rudman 1999) was tried first: its phi has a kink at the wall that the MLS Laplacian and
// divergence smear differently, and the dam break (10 across a) burst at T = 1.36-1.82 from
// a compressed corner whose pressure rose to 3-4 times the hydrostatic.
//
// Still first order at the wall: the wall values of phi's normal derivative and of the
// normal velocity are those at the wall particle (half a spacing off the wall for cell-
// centred particles), not extrapolated to the wall. Exact for the linear fields of the unit
// test (tests/unit/test_mirrored_wall_rows.cpp) and the column at rest
// (verification.hydrostatic: pressure error 9e-15, 587 mirrored rows).
//
// Measured against the default Neumann rows (off by default, hence):
//  - dam break, 10 across a (tests/verification/dam_break.yaml with the shift of A = 3 and
//    none of the shift options): the front came closer to the table early (+6.5%, +11.0%,
//    +8.8% at T = 0.84, 1.19, 1.43 against +4.8%, +14.2%, +15.6%), but the run stopped at
//    T = 1.65 (2.39 with Neumann rows): the corner between floor and wall compressed and its
//    pressure rose to 3-4 times the hydrostatic; with the case's settings it stopped at
//    T = 1.20 (10 across) and 1.26 (16);
//  - tutorial 01 (11 per edge): 60 degrees h +0.84%, w -2.33%, angle 61.6 (Neumann: +2.17%,
//    +1.82%, 60.2), interior density 1.014 (0.88); 120 degrees -0.82%, +2.18%, 119.3
//    (+0.41%, +2.49%, 120.2).
//
// The rows use the Laplacian table's basis and candidate lists, so their entries fold
// onto the table's entries (the matrix pattern is unchanged). A row whose completed
// neighbourhood is still degenerate keeps its Neumann row.
#include <vector>

#include "framework/core/types.hpp"
#include "framework/shape/shape_function_table.hpp"

namespace ispg {

class Simulation;
class WallsModule;

class MirroredWallRows {
 public:
  /// Builds the rows of the owned particles marked in `rows` on the candidate lists of `lap`
  /// (valid while `lap` is). Needs the particles' positions and supports of this step.
  void build(const Simulation& sim, const ShapeFunctionTable& lap, const std::vector<char>& rows,
             const WallsModule& walls);

  /// Whether owned particle p has a mirrored row.
  bool has_row(int p) const { return p < static_cast<int>(row_.size()) && row_[p] >= 0; }
  /// The row's Laplacian coefficient at entry k of the Laplacian table (p's row).
  double laplacian(int k) const { return folded_laplacian_[k]; }
  /// grad v^h at particle p (L(i, j) = d v_i / d x_j) of the continued field of the nodal
  /// vectors V (local size): sum over nodes and images of v' grad Psi^T (v' of the header).
  Mat3 velocity_gradient(int p, const std::vector<Vec3>& V) const;
  /// The images' Neumann shifts in the row, sum over images of lap Psi' 2 d n . V_p: with
  /// (rho / dt) times it, it is what (dt / rho) lap phi loses to them (the header's phi').
  double neumann_shift(int p, const std::vector<Vec3>& V) const { return shift_[row_[p]].dot(V[p]); }
  long long num_rows() const { return num_rows_; }

 private:
  struct Term {
    LocalIndex node;
    Vec3 gradient;
    Mat3 normals;  ///< 2 sum n n^T over the planes the image is reflected across (0: the node)
  };
  std::vector<int> row_;                 ///< per owned particle: its row, or -1
  std::vector<int> term_offsets_{0};     ///< per row: its terms
  std::vector<Term> terms_;
  std::vector<Vec3> shift_;              ///< per row: sum over images of lap Psi' 2 sum_planes d n
  std::vector<double> folded_laplacian_; ///< per entry of the Laplacian table
  long long num_rows_ = 0;
};

}  // namespace ispg
