#pragma once
// The table whose second derivatives form the Laplacians of Eq. 19 (viscous term) and
// Eq. 24 (pressure), chosen by the module's `laplacian` key:
//
//  - shape_hessian: the discretization's own shape-function table (the paper: second
//    derivatives of the linear-basis MLS functions; they do not reproduce the Laplacian
//    of a quadratic field, measured in the verification cases);
//  - quadratic_hessian: quadratic-basis MLS functions (which do), on the support of
//    discretization.quadratic_dilation, at the interior particles. Free-surface and wall
//    particles keep the shape table's entries: their pressure rows are Dirichlet and
//    Neumann rows, which need values and gradients only, and a quadratic fit there would
//    need a much larger support (a box corner has an octant of neighbours).
//
// The merged table has the rows of the wider candidate list, so every row of the shape
// table is an ordered subset of the same row here (galerkin_rows.hpp: entry_map).
#include <vector>

#include "framework/shape/shape_function_table.hpp"

namespace ispg {

class Simulation;

class LaplacianTable {
 public:
  explicit LaplacianTable(bool quadratic) : quadratic_(quadratic) {}

  /// The table for this configuration; `interior[p]` marks the owned particles whose rows
  /// get the quadratic functions. Valid until the next call or until the particles move.
  const ShapeFunctionTable& build(Simulation& sim, const std::vector<char>& interior);

 private:
  bool quadratic_;
  ShapeFunctionTable merged_;
};

}  // namespace ispg
