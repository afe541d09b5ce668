#include "framework/discretization/collocation_rows.hpp"

#include "framework/particles/particle_set.hpp"

namespace ispg {

void table_row_ids(const ParticleSet& ps, const ShapeFunctionTable& table, int p, std::vector<GlobalId>& ids) {
  ids.clear();
  for (int k = table.begin(p); k < table.end(p); ++k) ids.push_back(ps.global_id()[table.nodes[k]]);
}

DistributedMatrix make_collocation_matrix(MPI_Comm comm, const ParticleSet& ps, const ShapeFunctionTable& table) {
  const int n = ps.num_owned();
  DistributedMatrix matrix(comm, std::vector<GlobalId>(ps.global_id().begin(), ps.global_id().begin() + n));
  std::vector<GlobalId> cols;
  matrix.begin_pattern();
  for (int p = 0; p < n; ++p) {
    table_row_ids(ps, table, p, cols);
    matrix.add_pattern(ps.global_id()[p], cols.data(), static_cast<int>(cols.size()));
  }
  matrix.end_pattern();
  return matrix;
}

void fill_collocation_matrix(DistributedMatrix& matrix, const ParticleSet& ps, const ShapeFunctionTable& table,
                             const std::function<double(int, int)>& coefficient) {
  std::vector<GlobalId> cols;
  std::vector<double> vals;
  matrix.zero();
  for (int p = 0; p < ps.num_owned(); ++p) {
    table_row_ids(ps, table, p, cols);
    vals.clear();
    for (int k = table.begin(p); k < table.end(p); ++k) vals.push_back(coefficient(p, k));
    matrix.add(ps.global_id()[p], cols.data(), vals.data(), static_cast<int>(cols.size()));
  }
  matrix.end_fill();
}

}  // namespace ispg
