// Distributed assembly (DistributedMatrix) and every supported solver configuration
// (LinearSolver) on finite-difference matrices with known discrete solutions, at 1 and 2 ranks.
//
// The grid: n^3 interior nodes of the unit cube, h = 1/(n+1), homogeneous Dirichlet values
// outside. Global ids are a permutation of the node numbers scaled and shifted (not
// contiguous), ranks own z-slabs of uneven thickness (rank r gets weight r+1), and every
// rank lists its owned ids in descending id order (not grid order).
//
// Error bounds used below, all from formulas:
//  - SPD A with smallest eigenvalue lambda_min: ||x - u|| <= ||A x - b|| / lambda_min.
//  - 7-point Laplacian (1/h^2)(6, -1 x 6): lambda_min = (6/h^2)(1 - cos(pi h)).
//  - A = L + C with C skew-symmetric (central convection, constant velocity):
//    v^T A v = v^T L v, so ||A v|| >= lambda_min(L) ||v|| and the same bound holds.
//  - Edge weights k_e >= k_min: A_k >= k_min L (Loewner order), lambda_min >= k_min lambda_min(L).
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <string>
#include <unordered_map>
#include <vector>

#include "framework/core/error.hpp"
#include "framework/linalg/distributed_matrix.hpp"
#include "framework/linalg/linear_solver.hpp"
#include "framework/linalg/solver_parameters.hpp"

namespace {

using ispg::DistributedMatrix;
using ispg::GlobalId;
using ispg::LinearSolver;
using ispg::SolveReport;

int comm_rank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}
int comm_size() {
  int s = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &s);
  return s;
}

double global_norm(const std::vector<double>& v) {
  double local = 0.0;
  for (double x : v) local += x * x;
  double sum = 0.0;
  MPI_Allreduce(&local, &sum, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  return std::sqrt(sum);
}

std::vector<double> difference(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> d(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) d[i] = a[i] - b[i];
  return d;
}

/// The n^3 grid, its non-contiguous numbering and its uneven slab partition.
struct Grid {
  int n;
  double h;
  long long count;
  int rank, size;
  std::vector<long long> owned_nodes;  // grid index of each owned row, in owned_rows order
  std::vector<GlobalId> owned_ids;

  explicit Grid(int n_) : n(n_), h(1.0 / (n_ + 1)), count(1LL * n_ * n_ * n_), rank(comm_rank()), size(comm_size()) {
    for (long long node = 0; node < count; ++node)
      if (owner(node) == rank) owned_nodes.push_back(node);
    std::sort(owned_nodes.begin(), owned_nodes.end(), [&](long long a, long long b) { return id(a) > id(b); });
    for (long long node : owned_nodes) owned_ids.push_back(id(node));
  }

  // 7919 is prime and does not divide n^3, so node -> (7919 node) mod n^3 is a permutation.
  GlobalId id(long long node) const { return 3 * ((node * 7919) % count) + 5; }

  int k_of(long long node) const { return static_cast<int>(node / (1LL * n * n)); }
  int owner(long long node) const {
    const int k = k_of(node);
    const int total_weight = size * (size + 1) / 2;
    int first_plane_of_next = 0, weight = 0;
    for (int r = 0; r < size; ++r) {
      weight += r + 1;
      first_plane_of_next = n * weight / total_weight;
      if (k < first_plane_of_next) return r;
    }
    return size - 1;
  }
  void ijk(long long node, int& i, int& j, int& k) const {
    i = static_cast<int>(node % n);
    j = static_cast<int>((node / n) % n);
    k = static_cast<int>(node / (1LL * n * n));
  }
  double coord(int index) const { return (index + 1) * h; }
  /// Neighbour in direction d (0..5: -x,+x,-y,+y,-z,+z), or -1 outside the grid.
  long long neighbour(long long node, int d) const {
    int ijk_[3];
    ijk(node, ijk_[0], ijk_[1], ijk_[2]);
    const int axis = d / 2;
    ijk_[axis] += (d % 2 == 0) ? -1 : 1;
    if (ijk_[axis] < 0 || ijk_[axis] >= n) return -1;
    return ijk_[0] + 1LL * n * (ijk_[1] + 1LL * n * ijk_[2]);
  }
  /// Midpoint of the link from `node` in direction d (also for links to the boundary).
  void link_midpoint(long long node, int d, double& x, double& y, double& z) const {
    int i, j, k;
    ijk(node, i, j, k);
    double c[3] = {coord(i), coord(j), coord(k)};
    c[d / 2] += ((d % 2 == 0) ? -0.5 : 0.5) * h;
    x = c[0];
    y = c[1];
    z = c[2];
  }
  std::vector<double> owned_values(const std::function<double(long long)>& f) const {
    std::vector<double> v;
    for (long long node : owned_nodes) v.push_back(f(node));
    return v;
  }
  double lambda_min_laplacian() const { return 6.0 / (h * h) * (1.0 - std::cos(M_PI * h)); }
};

/// The manufactured discrete solution (any smooth, non-trivial grid function).
double exact_solution(const Grid& g, long long node) {
  int i, j, k;
  g.ijk(node, i, j, k);
  const double x = g.coord(i), y = g.coord(j), z = g.coord(k);
  return std::exp(x) * std::sin(M_PI * y) * std::cos(z) + 0.5 * x * y;
}

/// Edge weight: 1 for the Laplacian, or a variable conductivity in [0.5, 1.5].
using Conductivity = std::function<double(double, double, double)>;
double unit_conductivity(double, double, double) { return 1.0; }
double variable_conductivity(double x, double y, double z) {
  return 1.0 + 0.5 * std::sin(3.0 * x + 2.0 * y) * std::cos(5.0 * z);
}

/// Declares the pattern of the edge-assembled operator: each edge (node, node+e_d), d in
/// +x,+y,+z, is contributed by the owner of its first node to both rows.
void declare_edge_pattern(const Grid& g, DistributedMatrix& A) {
  A.begin_pattern();
  for (long long node : g.owned_nodes) {
    const GlobalId self = g.id(node);
    A.add_pattern(self, &self, 1);
    for (int d = 1; d < 6; d += 2) {
      const long long other = g.neighbour(node, d);
      if (other < 0) continue;
      const GlobalId pair[2] = {self, g.id(other)};
      A.add_pattern(pair[0], pair, 2);
      A.add_pattern(pair[1], pair, 2);
    }
  }
  A.end_pattern();
}

/// Sums k_e/h^2 [[1,-1],[-1,1]] over edges, and k/h^2 on the diagonal for each link to the
/// Dirichlet boundary. Returns how many contributions went to rows owned by another rank.
long long assemble_edges(const Grid& g, DistributedMatrix& A, const Conductivity& k) {
  const double s = 1.0 / (g.h * g.h);
  long long nonlocal = 0;
  A.zero();
  for (long long node : g.owned_nodes) {
    const GlobalId self = g.id(node);
    for (int d = 0; d < 6; ++d) {
      double x, y, z;
      g.link_midpoint(node, d, x, y, z);
      const double w = s * k(x, y, z);
      const long long other = g.neighbour(node, d);
      if (other < 0) {
        A.add(self, &self, &w, 1);
      } else if (d % 2 == 1) {  // edge in + direction: this rank adds both rows
        const GlobalId cols[2] = {self, g.id(other)};
        const double row_self[2] = {w, -w};
        const double row_other[2] = {-w, w};
        A.add(cols[0], cols, row_self, 2);
        A.add(cols[1], cols, row_other, 2);
        if (g.owner(other) != g.rank) ++nonlocal;
      }
    }
  }
  A.end_fill();
  long long total = 0;
  MPI_Allreduce(&nonlocal, &total, 1, MPI_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
  return total;
}

/// (A_k u)(node) by the stencil formula, row by row, without the matrix.
double edge_operator_row(const Grid& g, long long node, const Conductivity& k,
                         const std::function<double(long long)>& u) {
  const double s = 1.0 / (g.h * g.h);
  double sum = 0.0;
  for (int d = 0; d < 6; ++d) {
    double x, y, z;
    g.link_midpoint(node, d, x, y, z);
    const long long other = g.neighbour(node, d);
    sum += s * k(x, y, z) * (u(node) - (other < 0 ? 0.0 : u(other)));
  }
  return sum;
}

/// Convection-diffusion -lap(u) + beta . grad(u), central differences, assembled as
/// collocation rows by the row's owner (columns: neighbours, owned or ghost).
const double kBeta[3] = {20.0, 10.0, -5.0};  // cell Peclet |beta| h / 2 < 1 for n >= 10

double convection_coefficient(const Grid& g, int d) { return ((d % 2 == 0) ? -1.0 : 1.0) * kBeta[d / 2] / (2.0 * g.h); }

void assemble_convection_diffusion(const Grid& g, DistributedMatrix& A) {
  const double s = 1.0 / (g.h * g.h);
  auto row = [&](long long node, std::vector<GlobalId>& cols, std::vector<double>& vals) {
    cols = {g.id(node)};
    vals = {6.0 * s};
    for (int d = 0; d < 6; ++d) {
      const long long other = g.neighbour(node, d);
      if (other < 0) continue;
      cols.push_back(g.id(other));
      vals.push_back(-s + convection_coefficient(g, d));
    }
  };
  std::vector<GlobalId> cols;
  std::vector<double> vals;
  A.begin_pattern();
  for (long long node : g.owned_nodes) {
    row(node, cols, vals);
    A.add_pattern(cols[0], cols.data(), static_cast<int>(cols.size()));
  }
  A.end_pattern();
  for (long long node : g.owned_nodes) {
    row(node, cols, vals);
    A.add(cols[0], cols.data(), vals.data(), static_cast<int>(cols.size()));
  }
  A.end_fill();
}

double convection_diffusion_row(const Grid& g, long long node, const std::function<double(long long)>& u) {
  const double s = 1.0 / (g.h * g.h);
  double sum = 6.0 * s * u(node);
  for (int d = 0; d < 6; ++d) {
    const long long other = g.neighbour(node, d);
    if (other >= 0) sum += (-s + convection_coefficient(g, d)) * u(other);
  }
  return sum;
}

Teuchos::ParameterList solver_parameters(const std::string& solver, const std::string& preconditioner,
                                         bool reuse = true) {
  Teuchos::ParameterList p;
  p.set("solver", solver);
  p.set("preconditioner", preconditioner);
  p.set("tolerance", 1e-8);
  p.set("max_iterations", 2000);
  p.set("reuse_preconditioner", reuse);
  return p;
}

void print(const SolveReport& r, const std::string& problem) {
  if (comm_rank() == 0) std::cout << "[ " << comm_size() << " ranks, " << problem << " ] " << r.to_string() << "\n";
}

/// Checks the report against an independent residual and the error against its bound.
void expect_solved(const SolveReport& r, const DistributedMatrix& A, const std::vector<double>& b,
                   const std::vector<double>& x, const std::vector<double>& exact, double lambda_min_bound,
                   int max_iterations = 2000) {
  EXPECT_TRUE(r.converged) << r.to_string();
  EXPECT_LE(r.relative_residual, r.tolerance) << r.to_string();
  EXPECT_GT(r.iterations, 0);
  EXPECT_LT(r.iterations, max_iterations);
  const double b_norm = global_norm(b);
  const double independent = global_norm(difference(b, A.apply(x))) / b_norm;
  EXPECT_NEAR(independent, r.relative_residual, 1e-3 * r.tolerance + 1e-14);
  const double error = global_norm(difference(x, exact));
  EXPECT_LE(error, r.tolerance * b_norm / lambda_min_bound)
      << "error " << error << " against exact discrete solution norm " << global_norm(exact);
}

// ---------------------------------------------------------------------------------------

TEST(DistributedMatrix, EdgeAssemblyWithNonlocalRowsReproducesTheStencil) {
  const Grid g(12);
  DistributedMatrix A(MPI_COMM_WORLD, g.owned_ids);
  declare_edge_pattern(g, A);
  const long long nonlocal = assemble_edges(g, A, variable_conductivity);
  if (g.size > 1) EXPECT_GT(nonlocal, 0) << "the test must exercise the Export path";
  else EXPECT_EQ(nonlocal, 0);

  const long long n = g.n;
  EXPECT_EQ(A.global_rows(), n * n * n);
  EXPECT_EQ(A.global_nonzeros(), n * n * n + 6 * n * n * (n - 1));  // diagonal + 2 per edge

  const auto u = [&](long long node) { return exact_solution(g, node); };
  const std::vector<double> Au = A.apply(g.owned_values(u));
  const std::vector<double> expected =
      g.owned_values([&](long long node) { return edge_operator_row(g, node, variable_conductivity, u); });
  EXPECT_LE(global_norm(difference(Au, expected)), 1e-12 * global_norm(expected));
}

/// Owned nodes (in owned_rows order) then their off-rank neighbours: a ParticleSet-like
/// local numbering for the add_local fast path.
std::vector<long long> owned_then_ghost_nodes(const Grid& g) {
  std::vector<long long> nodes = g.owned_nodes;
  std::vector<long long> ghosts;
  for (long long node : g.owned_nodes)
    for (int d = 0; d < 6; ++d) {
      const long long other = g.neighbour(node, d);
      if (other >= 0 && g.owner(other) != g.rank) ghosts.push_back(other);
    }
  std::sort(ghosts.begin(), ghosts.end());
  ghosts.erase(std::unique(ghosts.begin(), ghosts.end()), ghosts.end());
  nodes.insert(nodes.end(), ghosts.begin(), ghosts.end());
  return nodes;
}

TEST(DistributedMatrix, LocalIndexAssemblyMatchesGlobalIdAssembly) {
  const Grid g(12);
  const std::vector<long long> nodes = owned_then_ghost_nodes(g);
  std::vector<GlobalId> local_ids;
  std::unordered_map<long long, int> local_of;
  for (long long node : nodes) {
    local_of[node] = static_cast<int>(local_ids.size());
    local_ids.push_back(g.id(node));
  }
  DistributedMatrix by_id(MPI_COMM_WORLD, g.owned_ids), by_local(MPI_COMM_WORLD, g.owned_ids);
  declare_edge_pattern(g, by_id);
  declare_edge_pattern(g, by_local);
  assemble_edges(g, by_id, variable_conductivity);

  // The same edge sums through add_local; rows of ghost nodes are shared rows.
  by_local.set_local_ids(local_ids);
  const double s = 1.0 / (g.h * g.h);
  for (long long node : g.owned_nodes) {
    const int self = local_of.at(node);
    for (int d = 0; d < 6; ++d) {
      double x, y, z;
      g.link_midpoint(node, d, x, y, z);
      const double w = s * variable_conductivity(x, y, z);
      const long long other = g.neighbour(node, d);
      if (other < 0) {
        by_local.add_local(self, &self, &w, 1);
      } else if (d % 2 == 1) {
        const int cols[2] = {self, local_of.at(other)};
        const double row_self[2] = {w, -w}, row_other[2] = {-w, w};
        by_local.add_local(cols[0], cols, row_self, 2);
        by_local.add_local(cols[1], cols, row_other, 2);
      }
    }
  }
  by_local.end_fill();
  const std::vector<double> u = g.owned_values([&](long long node) { return exact_solution(g, node); });
  const std::vector<double> a = by_id.apply(u), b = by_local.apply(u);
  EXPECT_LE(global_norm(difference(a, b)), 1e-14 * global_norm(a));

  // An entry outside the pattern is named by its global ids.
  by_local.zero();
  const long long node = g.owned_nodes.front();
  const long long far = g.neighbour(g.neighbour(node, 1) >= 0 ? g.neighbour(node, 1) : g.neighbour(node, 0),
                                    g.neighbour(node, 1) >= 0 ? 1 : 0);
  ASSERT_EQ(g.owner(far), g.rank);  // same z-plane, same slab
  const int row = local_of.at(node), far_local = local_of.at(far);
  const double one = 1.0;
  try {
    by_local.add_local(row, &far_local, &one, 1);
    ADD_FAILURE() << "adding outside the pattern must throw";
  } catch (const ispg::Error& e) {
    EXPECT_NE(std::string(e.what()).find(std::to_string(g.id(far))), std::string::npos) << e.what();
  }
  // A local particle whose id is neither owned nor in the pattern is rejected up front.
  std::vector<GlobalId> with_stranger = local_ids;
  with_stranger.push_back(1);  // ids are 3 m + 5: 1 is no particle
  EXPECT_THROW(by_local.set_local_ids(with_stranger), ispg::Error);
}

TEST(DistributedMatrix, RejectsEntriesOutsideThePattern) {
  const Grid g(6);
  DistributedMatrix A(MPI_COMM_WORLD, g.owned_ids);
  declare_edge_pattern(g, A);
  const GlobalId row = g.owned_ids.front();
  // Node 0 and the node two steps along +x are never coupled by a 7-point stencil.
  const long long node = g.owned_nodes.front();
  const long long far = g.neighbour(g.neighbour(node, 1) >= 0 ? g.neighbour(node, 1) : g.neighbour(node, 0),
                                    g.neighbour(node, 1) >= 0 ? 1 : 0);
  ASSERT_GE(far, 0);
  const GlobalId far_id = g.id(far);
  const double one = 1.0;
  try {
    A.add(row, &far_id, &one, 1);
    ADD_FAILURE() << "adding outside the pattern must throw";
  } catch (const ispg::Error& e) {
    EXPECT_NE(std::string(e.what()).find(std::to_string(far_id)), std::string::npos) << e.what();
  }
  const GlobalId unknown_row = 1;  // ids are 3 m + 5: 1 is no particle
  EXPECT_THROW(A.add(unknown_row, &row, &one, 1), ispg::Error);
}

TEST(DistributedMatrix, ColumnOwnedByNoRankIsReportedOnEveryRank) {
  const Grid g(4);
  DistributedMatrix A(MPI_COMM_WORLD, g.owned_ids);
  A.begin_pattern();
  const GlobalId orphan = 2;  // not of the form 3 m + 5
  if (g.rank == g.size - 1) {  // the last rank owns the thickest slab, never an empty one
    const GlobalId cols[2] = {g.owned_ids[0], orphan};
    A.add_pattern(g.owned_ids[0], cols, 2);
  }
  try {
    A.end_pattern();
    ADD_FAILURE() << "end_pattern must throw on every rank";
  } catch (const ispg::Error& e) {
    EXPECT_NE(std::string(e.what()).find("column id 2 "), std::string::npos) << e.what();
  }
}

TEST(DistributedMatrix, IdOwnedTwiceIsRejected) {
  std::vector<GlobalId> ids = {10, 11, 10};
  EXPECT_THROW(DistributedMatrix(MPI_COMM_WORLD, ids), ispg::Error);
  if (comm_size() > 1) {
    std::vector<GlobalId> shared = {7, 100 + comm_rank()};  // every rank claims id 7
    EXPECT_THROW(DistributedMatrix(MPI_COMM_WORLD, shared), ispg::Error);
  }
}

// ---------------------------------------------------------------------------------------

struct Configuration {
  std::string solver;
  std::string preconditioner;
  bool repartition;  // MueLu repartitions coarse levels with Zoltan2 by the particle positions
};

std::string configuration_name(const testing::TestParamInfo<Configuration>& info) {
  return info.param.solver + "_" + info.param.preconditioner + (info.param.repartition ? "_repartition" : "");
}

class LaplacianSolve : public testing::TestWithParam<Configuration> {};

TEST_P(LaplacianSolve, ReachesToleranceAndExactDiscreteSolution) {
  const Configuration c = GetParam();
  const Grid g(20);
  DistributedMatrix A(MPI_COMM_WORLD, g.owned_ids);
  declare_edge_pattern(g, A);
  assemble_edges(g, A, unit_conductivity);

  const auto u = [&](long long node) { return exact_solution(g, node); };
  const std::vector<double> exact = g.owned_values(u);
  const std::vector<double> b =
      g.owned_values([&](long long node) { return edge_operator_row(g, node, unit_conductivity, u); });

  Teuchos::ParameterList p = solver_parameters(c.solver, c.preconditioner);
  if (c.repartition) p.sublist("muelu").set("repartition: enable", true);
  LinearSolver solver("laplacian", p);
  if (c.repartition) {
    std::vector<ispg::Vec3> positions;
    for (long long node : g.owned_nodes) {
      int i, j, k;
      g.ijk(node, i, j, k);
      positions.emplace_back(g.coord(i), g.coord(j), g.coord(k));
    }
    solver.set_coordinates(positions);
  }
  std::vector<double> x(b.size(), 0.0);
  const SolveReport r = solver.solve(A, b, x);
  print(r, "Laplacian 20^3");
  EXPECT_FALSE(r.preconditioner_reused);
  expect_solved(r, A, b, x, exact, g.lambda_min_laplacian());
}

INSTANTIATE_TEST_SUITE_P(EveryConfiguration, LaplacianSolve,
                         testing::Values(Configuration{"cg", "muelu", false}, Configuration{"cg", "muelu", true},
                                         Configuration{"cg", "ifpack2_relaxation", false},
                                         Configuration{"cg", "ifpack2_ilut", false},
                                         Configuration{"cg", "none", false},
                                         Configuration{"gmres", "muelu", false},
                                         Configuration{"gmres", "ifpack2_ilut", false},
                                         Configuration{"gmres", "ifpack2_relaxation", false},
                                         Configuration{"bicgstab", "ifpack2_ilut", false},
                                         Configuration{"bicgstab", "muelu", false},
                                         Configuration{"bicgstab", "ifpack2_relaxation", false}),
                         configuration_name);

class ConvectionDiffusionSolve : public testing::TestWithParam<Configuration> {};

TEST_P(ConvectionDiffusionSolve, NonsymmetricMatrixReachesTolerance) {
  const Configuration c = GetParam();
  const Grid g(20);
  DistributedMatrix A(MPI_COMM_WORLD, g.owned_ids);
  assemble_convection_diffusion(g, A);
  const auto u = [&](long long node) { return exact_solution(g, node); };
  const std::vector<double> exact = g.owned_values(u);
  const std::vector<double> b = g.owned_values([&](long long node) { return convection_diffusion_row(g, node, u); });
  LinearSolver solver("convection-diffusion", solver_parameters(c.solver, c.preconditioner));
  std::vector<double> x(b.size(), 0.0);
  const SolveReport r = solver.solve(A, b, x);
  print(r, "convection-diffusion 20^3");
  expect_solved(r, A, b, x, exact, g.lambda_min_laplacian());
}

INSTANTIATE_TEST_SUITE_P(NonsymmetricSolvers, ConvectionDiffusionSolve,
                         testing::Values(Configuration{"gmres", "muelu", false},
                                         Configuration{"gmres", "ifpack2_ilut", false},
                                         Configuration{"gmres", "ifpack2_relaxation", false},
                                         Configuration{"bicgstab", "ifpack2_ilut", false},
                                         Configuration{"bicgstab", "muelu", false},
                                         Configuration{"bicgstab", "none", false}),
                         configuration_name);

// ---------------------------------------------------------------------------------------

class RefillSolve : public testing::TestWithParam<Configuration> {};

TEST_P(RefillSolve, NewValuesOnTheSameGraphReuseThePreconditionerAndSolveCorrectly) {
  const Configuration c = GetParam();
  const Grid g(16);
  DistributedMatrix A(MPI_COMM_WORLD, g.owned_ids);
  declare_edge_pattern(g, A);
  LinearSolver solver("refill", solver_parameters(c.solver, c.preconditioner));
  const auto u = [&](long long node) { return exact_solution(g, node); };
  const std::vector<double> exact = g.owned_values(u);

  // First the Laplacian, then a variable conductivity on the same graph, then back.
  const Conductivity sequence[3] = {unit_conductivity, variable_conductivity, unit_conductivity};
  const double k_min[3] = {1.0, 0.5, 1.0};
  std::vector<double> x(exact.size(), 0.0);
  for (int step = 0; step < 3; ++step) {
    assemble_edges(g, A, sequence[step]);
    const std::vector<double> b =
        g.owned_values([&](long long node) { return edge_operator_row(g, node, sequence[step], u); });
    std::fill(x.begin(), x.end(), 0.0);
    const SolveReport r = solver.solve(A, b, x);
    print(r, "refill step " + std::to_string(step) + ", 16^3");
    EXPECT_EQ(r.preconditioner_reused, step > 0) << "step " << step;
    expect_solved(r, A, b, x, exact, k_min[step] * g.lambda_min_laplacian());
  }

  // A new pattern (same shape, new graph) must not reuse the old setup.
  declare_edge_pattern(g, A);
  assemble_edges(g, A, unit_conductivity);
  const std::vector<double> b =
      g.owned_values([&](long long node) { return edge_operator_row(g, node, unit_conductivity, u); });
  std::fill(x.begin(), x.end(), 0.0);
  const SolveReport r = solver.solve(A, b, x);
  EXPECT_FALSE(r.preconditioner_reused);
  expect_solved(r, A, b, x, exact, g.lambda_min_laplacian());
}

INSTANTIATE_TEST_SUITE_P(ReusablePreconditioners, RefillSolve,
                         testing::Values(Configuration{"cg", "muelu", false},
                                         Configuration{"cg", "ifpack2_relaxation", false},
                                         Configuration{"gmres", "ifpack2_ilut", false}),
                         configuration_name);

TEST(LinearSolver, ReuseOffRebuildsEveryTime) {
  const Grid g(10);
  DistributedMatrix A(MPI_COMM_WORLD, g.owned_ids);
  declare_edge_pattern(g, A);
  LinearSolver solver("no reuse", solver_parameters("cg", "muelu", /*reuse=*/false));
  const auto u = [&](long long node) { return exact_solution(g, node); };
  for (int step = 0; step < 2; ++step) {
    assemble_edges(g, A, unit_conductivity);
    const std::vector<double> b =
        g.owned_values([&](long long node) { return edge_operator_row(g, node, unit_conductivity, u); });
    std::vector<double> x(b.size(), 0.0);
    const SolveReport r = solver.solve(A, b, x);
    EXPECT_FALSE(r.preconditioner_reused);
    expect_solved(r, A, b, x, g.owned_values(u), g.lambda_min_laplacian());
  }
}

TEST(LinearSolver, MultigridNeedsFarFewerIterationsThanUnpreconditionedCG) {
  // Unpreconditioned CG needs O(sqrt(kappa)) ~ O(n) iterations; a working multigrid V-cycle
  // needs a number nearly independent of n. A broken coarse solve (the KLU2 problem at 2
  // ranks) shows up here as a stall long before it shows up as a wrong answer.
  const Grid g(20);
  DistributedMatrix A(MPI_COMM_WORLD, g.owned_ids);
  declare_edge_pattern(g, A);
  assemble_edges(g, A, unit_conductivity);
  const auto u = [&](long long node) { return exact_solution(g, node); };
  const std::vector<double> b =
      g.owned_values([&](long long node) { return edge_operator_row(g, node, unit_conductivity, u); });
  std::vector<double> x(b.size(), 0.0);
  LinearSolver plain("plain", solver_parameters("cg", "none"));
  const SolveReport r_plain = plain.solve(A, b, x);
  std::fill(x.begin(), x.end(), 0.0);
  LinearSolver amg("amg", solver_parameters("cg", "muelu"));
  const SolveReport r_amg = amg.solve(A, b, x);
  print(r_plain, "Laplacian 20^3");
  print(r_amg, "Laplacian 20^3");
  EXPECT_LT(3 * r_amg.iterations, r_plain.iterations);
}

TEST(LinearSolver, NonzeroInitialGuessAndZeroRightHandSide) {
  const Grid g(10);
  DistributedMatrix A(MPI_COMM_WORLD, g.owned_ids);
  declare_edge_pattern(g, A);
  assemble_edges(g, A, unit_conductivity);
  const auto u = [&](long long node) { return exact_solution(g, node); };
  const std::vector<double> exact = g.owned_values(u);
  const std::vector<double> b =
      g.owned_values([&](long long node) { return edge_operator_row(g, node, unit_conductivity, u); });
  LinearSolver solver("guess", solver_parameters("gmres", "ifpack2_relaxation"));
  // Starting from the exact solution perturbed: the relative residual is still ||b-Ax||/||b||.
  std::vector<double> x = exact;
  for (double& v : x) v *= 1.01;
  const SolveReport r = solver.solve(A, b, x);
  expect_solved(r, A, b, x, exact, g.lambda_min_laplacian());

  std::vector<double> zero_b(b.size(), 0.0);
  std::vector<double> y(b.size(), 3.0);
  const SolveReport rz = solver.solve(A, zero_b, y);
  EXPECT_TRUE(rz.converged);
  EXPECT_EQ(global_norm(y), 0.0);
}

TEST(LinearSolver, RepartitioningWithoutCoordinatesIsAnError) {
  const Grid g(6);
  DistributedMatrix A(MPI_COMM_WORLD, g.owned_ids);
  declare_edge_pattern(g, A);
  assemble_edges(g, A, unit_conductivity);
  Teuchos::ParameterList p = solver_parameters("cg", "muelu");
  p.sublist("muelu").set("repartition: enable", true);
  LinearSolver solver("repartition", p);
  std::vector<double> b(g.owned_ids.size(), 1.0), x(g.owned_ids.size(), 0.0);
  try {
    solver.solve(A, b, x);
    ADD_FAILURE() << "repartitioning needs coordinates";
  } catch (const ispg::Error& e) {
    EXPECT_NE(std::string(e.what()).find("set_coordinates"), std::string::npos) << e.what();
  }
}

TEST(LinearSolver, FailureIsReportedOrThrownOnRequest) {
  const Grid g(12);
  DistributedMatrix A(MPI_COMM_WORLD, g.owned_ids);
  declare_edge_pattern(g, A);
  assemble_edges(g, A, unit_conductivity);
  const std::vector<double> b = g.owned_values([&](long long node) { return 1.0 + 0.001 * static_cast<double>(node); });
  Teuchos::ParameterList p = solver_parameters("cg", "none");
  p.set("max_iterations", 3);
  std::vector<double> x(b.size(), 0.0);
  {
    LinearSolver solver("capped", p);
    const SolveReport r = solver.solve(A, b, x);
    EXPECT_FALSE(r.converged);
    EXPECT_LE(r.iterations, 3);
    EXPECT_GT(r.relative_residual, r.tolerance);
    EXPECT_NE(r.to_string().find("did NOT converge"), std::string::npos) << r.to_string();
  }
  p.set("throw_on_failure", true);
  LinearSolver throwing("capped", p);
  std::fill(x.begin(), x.end(), 0.0);
  try {
    throwing.solve(A, b, x);
    ADD_FAILURE() << "throw_on_failure must throw";
  } catch (const ispg::Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("capped: cg + none"), std::string::npos) << m;
    EXPECT_NE(m.find("tolerance 1e-08"), std::string::npos) << m;
    EXPECT_NE(m.find("iterations"), std::string::npos) << m;
  }
}

}  // namespace
