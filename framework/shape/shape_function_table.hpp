#pragma once
// Shape-function values and derivatives at a set of evaluation points, in the compressed-
// row layout of NeighbourList: entry k in [offsets[p], offsets[p+1]) belongs to evaluation
// point p and node nodes[k]. Nodes of the candidate list that lie outside the support keep
// their (zero) entries, so a sparsity pattern built from the candidates stays valid.
#include <vector>

#include "framework/core/types.hpp"
#include "framework/shape/basis.hpp"

namespace ispg {

struct ShapeFunctionTable {
  std::vector<int> offsets{0};
  std::vector<LocalIndex> nodes;
  std::vector<double> value;    ///< Psi_J(x_p)
  std::vector<Vec3> gradient;   ///< grad Psi_J(x_p); filled when order >= 1
  std::vector<Mat3> hessian;    ///< second derivatives of Psi_J at x_p; filled when order == 2
  int order = 0;                ///< highest derivative order computed
  int num_nodes = 0;            ///< number of nodes the table was built on (nodal field size)
  Basis basis = Basis::Linear;

  int num_points() const { return static_cast<int>(offsets.size()) - 1; }
  int begin(int p) const { return offsets[p]; }
  int end(int p) const { return offsets[p + 1]; }
  std::size_t num_entries() const { return nodes.size(); }
};

}  // namespace ispg
