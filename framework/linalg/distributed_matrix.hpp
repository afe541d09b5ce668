#pragma once
// A distributed sparse matrix over particles, assembled on a graph that is built once and
// refilled many times. Rows and columns are particle global ids; each rank owns the rows of
// its owned particles. Tpetra stays behind the pimpl: this header includes no Trilinos
// header (Tpetra/Belos/MueLu take ~7 s and 0.5 GB per translation unit).
//
// Two assembly forms share one code path:
//  (a) collocation rows: the owner of particle I adds row I with the global ids of its
//      neighbours (owned or ghost) as columns;
//  (b) Galerkin sums over quadrature points: the owner of point K adds w_K A(I,K) B(J,K)
//      into rows I that may be owned by another rank. Contributions to owned rows go straight
//      into the owned matrix; those to rows owned elsewhere ("shared" rows) are summed locally
//      and sent to the owners in end_fill() by one Export with ADD combine mode (the Nalu-Wind
//      owned / shared-not-owned pattern; the reasons are in distributed_matrix.cpp).
//
// Life cycle:
//   DistributedMatrix A(comm, owned_ids);
//   A.begin_pattern(); A.add_pattern(row, cols, n) ...; A.end_pattern();   // collective
//   repeat: A.zero(); A.add(row, cols, vals, n) ...; A.end_fill();          // end_fill collective
// end_pattern() leaves the matrix zeroed and ready for add(), so the first zero() is optional.
#include <mpi.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "framework/core/types.hpp"

namespace ispg {

namespace linalg_detail {
struct MatrixAccess;  // framework/linalg/tpetra_backend.hpp: the solver's way to the Tpetra matrix
}

class DistributedMatrix {
 public:
  /// Row map = `owned_rows`, in this order: entry i of every owned vector (apply(), the
  /// solver's b and x) belongs to owned_rows[i]. Ids need not be contiguous but must be >= 0,
  /// and each must be owned by exactly one rank (checked, collective). A moved-from matrix
  /// may only be destroyed or assigned to.
  DistributedMatrix(MPI_Comm comm, const std::vector<GlobalId>& owned_rows);
  ~DistributedMatrix();
  DistributedMatrix(DistributedMatrix&&) noexcept;
  DistributedMatrix& operator=(DistributedMatrix&&) noexcept;
  DistributedMatrix(const DistributedMatrix&) = delete;
  DistributedMatrix& operator=(const DistributedMatrix&) = delete;

  /// Starts a new sparsity pattern; discards the previous graph and values.
  void begin_pattern();
  /// Declares entries (row, cols[0..n)). `row` may be owned by another rank (Galerkin
  /// form); repeated entries are merged.
  void add_pattern(GlobalId row, const GlobalId* cols, int n);
  /// Builds the graph (collective). Throws ispg::Error on every rank when a row or column
  /// id is owned by no rank. Afterwards all values are zero and add() may be called.
  void end_pattern();

  /// Sets every value to zero and reopens the matrix for add(); keeps the graph.
  void zero();
  /// Sums vals[0..n) into (row, cols[k]). Entries must be in the pattern (ispg::Error
  /// otherwise; the entries before the bad one are summed); `row` may be owned by another
  /// rank. Purely local: no communication.
  void add(GlobalId row, const GlobalId* cols, const double* vals, int n);
  /// Fast path for assembly loops over particles. `local_ids[p]` is the global id of local
  /// particle p (owned particles first, then ghosts, as in ParticleSet). Call after
  /// end_pattern(); stays valid until the next begin_pattern(). Every id must be owned by
  /// this rank or appear in its pattern (as a row or a column), unless `allow_unknown`:
  /// then particles outside the pattern (ghosts beyond every support) are accepted and an
  /// add_local() that uses one throws.
  void set_local_ids(const std::vector<GlobalId>& local_ids, bool allow_unknown = false);
  /// As add(), with the row and the columns given as local particle indices (see
  /// set_local_ids): no global-id hash lookups (bench_solver_iterations prints both refill
  /// times).
  void add_local(LocalIndex row, const LocalIndex* cols, const double* vals, int n);

  /// Where entry (row, cols[k]) (local particle indices, see set_local_ids) lives in the
  /// value arrays, for assembly loops that refill the same graph many times: out[k] is a
  /// slot for add_at(). Valid until the next begin_pattern(). Throws like add_local() for an
  /// entry outside the pattern.
  void locate_local(LocalIndex row, const LocalIndex* cols, int n, std::int32_t* out) const;
  /// Sums `value` into the entry at `slot` (from locate_local); purely local, no checks.
  void add_at(std::int32_t slot, double value);
  /// Sends the contributions to rows owned elsewhere to their owners and completes the
  /// matrix (collective). The matrix can then be applied and solved with.
  void end_fill();

  /// y = A x for owned entries (collective); x_owned and the result follow owned_rows().
  std::vector<double> apply(const std::vector<double>& x_owned) const;

  long long global_rows() const;
  /// Stored entries of the assembled (owned) graph, summed over ranks.
  long long global_nonzeros() const;
  int owned_row_count() const;
  const std::vector<GlobalId>& owned_rows() const;
  MPI_Comm comm() const;
  /// True between end_fill() and the next zero()/add()/begin_pattern().
  bool is_fill_complete() const;
  /// Changes whenever end_pattern() builds a new graph (unique over all matrices in the
  /// process), so a solver can tell that the symbolic structure is unchanged and reuse
  /// its preconditioner setup. 0 before the first pattern.
  std::uint64_t graph_version() const;

 private:
  friend struct linalg_detail::MatrixAccess;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ispg
