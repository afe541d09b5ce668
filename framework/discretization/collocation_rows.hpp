#pragma once
// Collocation operators: one matrix row per owned particle, whose columns are the nodes
// of that particle's shape-function table (the particle's neighbours). The pressure
// equation (Eq. 24-26), the Poisson and diffusion modules assemble this way.
#include <functional>
#include <vector>

#include "framework/linalg/distributed_matrix.hpp"
#include "framework/shape/shape_function_table.hpp"

namespace ispg {

class ParticleSet;

/// The global ids of the nodes of row p of `table` (into `ids`, replaced): the column ids
/// of a collocation row, or of a Galerkin quadrature point's trial nodes.
void table_row_ids(const ParticleSet& particles, const ShapeFunctionTable& table, int p, std::vector<GlobalId>& ids);

/// A DistributedMatrix over the owned particles with the graph of `table` (rows p, columns
/// the global ids of table.nodes in row p). Duplicate global ids in a row (periodic images
/// of one particle) are summed.
DistributedMatrix make_collocation_matrix(MPI_Comm comm, const ParticleSet& particles,
                                          const ShapeFunctionTable& table);

/// Refills the values: entry k of row p is coefficient(p, k), k indexing the table.
/// Collective (ends the fill).
void fill_collocation_matrix(DistributedMatrix& matrix, const ParticleSet& particles,
                             const ShapeFunctionTable& table,
                             const std::function<double(int p, int k)>& coefficient);

}  // namespace ispg
