// Iterations and seconds of every linear-solver configuration on the 3D 7-point Laplacian,
// with and without preconditioner reuse, at whatever number of ranks it is started on.
//
//   mpiexec -n 2 build/bin/bench_solver_iterations [sizes, default 20,40]
//
// For each grid size n (n^3 unknowns, non-contiguous ids, uneven z-slabs as in
// tests/mpi/test_linear_solvers.cpp, edge-wise assembly with contributions to rows owned by
// other ranks) and each configuration, three systems are solved on one graph: the Laplacian,
// then two variable-conductivity refills (k = 1 + 0.5 sin(..), two phases). "first" is the
// setup from scratch; "refill" is the mean of the two refills, with the preconditioner
// refreshed (reuse on) or rebuilt (reuse off). Also shown: MueLu variants that explain the
// default coarse solver (KLU2 is wrong on more than one rank on this platform).
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "framework/linalg/distributed_matrix.hpp"
#include "framework/linalg/linear_solver.hpp"
#include "framework/linalg/solver_parameters.hpp"
#include "framework/parallel/runtime.hpp"

namespace {

using ispg::DistributedMatrix;
using ispg::GlobalId;

struct Grid {
  int n;
  double h;
  long long count;
  int rank = 0, size = 1;
  std::vector<long long> owned_nodes;
  std::vector<GlobalId> owned_ids;

  explicit Grid(int n_) : n(n_), h(1.0 / (n_ + 1)), count(1LL * n_ * n_ * n_) {
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    for (long long node = 0; node < count; ++node)
      if (owner(node) == rank) owned_nodes.push_back(node);
    std::sort(owned_nodes.begin(), owned_nodes.end(), [&](long long a, long long b) { return id(a) > id(b); });
    for (long long node : owned_nodes) owned_ids.push_back(id(node));
  }
  GlobalId id(long long node) const { return 3 * ((node * 7919) % count) + 5; }
  int owner(long long node) const {
    const int k = static_cast<int>(node / (1LL * n * n));
    const int total = size * (size + 1) / 2;
    int weight = 0;
    for (int r = 0; r < size; ++r) {
      weight += r + 1;
      if (k < n * weight / total) return r;
    }
    return size - 1;
  }
  void ijk(long long node, int c[3]) const {
    c[0] = static_cast<int>(node % n);
    c[1] = static_cast<int>((node / n) % n);
    c[2] = static_cast<int>(node / (1LL * n * n));
  }
  long long neighbour(long long node, int d) const {
    int c[3];
    ijk(node, c);
    c[d / 2] += (d % 2 == 0) ? -1 : 1;
    if (c[d / 2] < 0 || c[d / 2] >= n) return -1;
    return c[0] + 1LL * n * (c[1] + 1LL * n * c[2]);
  }
  ispg::Vec3 position(long long node) const {
    int c[3];
    ijk(node, c);
    return {(c[0] + 1) * h, (c[1] + 1) * h, (c[2] + 1) * h};
  }
};

using Conductivity = std::function<double(const ispg::Vec3&)>;

void declare_pattern(const Grid& g, DistributedMatrix& A) {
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

void assemble(const Grid& g, DistributedMatrix& A, const Conductivity& k) {
  const double s = 1.0 / (g.h * g.h);
  A.zero();
  for (long long node : g.owned_nodes) {
    const GlobalId self = g.id(node);
    for (int d = 0; d < 6; ++d) {
      ispg::Vec3 mid = g.position(node);
      mid[d / 2] += ((d % 2 == 0) ? -0.5 : 0.5) * g.h;
      const double w = s * k(mid);
      const long long other = g.neighbour(node, d);
      if (other < 0) {
        A.add(self, &self, &w, 1);
      } else if (d % 2 == 1) {
        const GlobalId cols[2] = {self, g.id(other)};
        const double a[2] = {w, -w}, b[2] = {-w, w};
        A.add(cols[0], cols, a, 2);
        A.add(cols[1], cols, b, 2);
      }
    }
  }
  A.end_fill();
}

/// The same sums through add_local: local particle numbering = owned nodes, then ghosts.
struct LocalNumbering {
  std::vector<GlobalId> ids;
  std::vector<int> of_node;  // dense over grid nodes, so the lookup costs nothing in the timing
  explicit LocalNumbering(const Grid& g) : of_node(static_cast<std::size_t>(g.count), -1) {
    std::vector<long long> ghosts;
    for (long long node : g.owned_nodes) {
      of_node[static_cast<std::size_t>(node)] = static_cast<int>(ids.size());
      ids.push_back(g.id(node));
      for (int d = 0; d < 6; ++d) {
        const long long other = g.neighbour(node, d);
        if (other >= 0 && g.owner(other) != g.rank) ghosts.push_back(other);
      }
    }
    std::sort(ghosts.begin(), ghosts.end());
    ghosts.erase(std::unique(ghosts.begin(), ghosts.end()), ghosts.end());
    for (long long node : ghosts) {
      of_node[static_cast<std::size_t>(node)] = static_cast<int>(ids.size());
      ids.push_back(g.id(node));
    }
  }
};

void assemble_local(const Grid& g, const LocalNumbering& local, DistributedMatrix& A, const Conductivity& k) {
  const double s = 1.0 / (g.h * g.h);
  A.zero();
  for (long long node : g.owned_nodes) {
    const int self = local.of_node[static_cast<std::size_t>(node)];
    for (int d = 0; d < 6; ++d) {
      ispg::Vec3 mid = g.position(node);
      mid[d / 2] += ((d % 2 == 0) ? -0.5 : 0.5) * g.h;
      const double w = s * k(mid);
      const long long other = g.neighbour(node, d);
      if (other < 0) {
        A.add_local(self, &self, &w, 1);
      } else if (d % 2 == 1) {
        const int cols[2] = {self, local.of_node[static_cast<std::size_t>(other)]};
        const double a[2] = {w, -w}, b[2] = {-w, w};
        A.add_local(cols[0], cols, a, 2);
        A.add_local(cols[1], cols, b, 2);
      }
    }
  }
  A.end_fill();
}

struct Configuration {
  std::string label;
  Teuchos::ParameterList params;
  bool coordinates = false;
};

Configuration make(const std::string& label, const std::string& solver, const std::string& prec,
                   Teuchos::ParameterList muelu = Teuchos::ParameterList(), bool coordinates = false) {
  Configuration c;
  c.label = label;
  c.params.set("solver", solver);
  c.params.set("preconditioner", prec);
  c.params.set("tolerance", 1e-8);
  c.params.set("max_iterations", 400);
  if (muelu.numParams() > 0) c.params.set("muelu", muelu);
  c.coordinates = coordinates;
  return c;
}

std::vector<Configuration> configurations() {
  Teuchos::ParameterList klu2;
  klu2.set("coarse: type", std::string("KLU2"));
  Teuchos::ParameterList klu2_repartition = klu2;
  klu2_repartition.set("repartition: enable", true);
  klu2_repartition.set("repartition: partitioner", std::string("zoltan2"));
  klu2_repartition.set("repartition: start level", 1);
  klu2_repartition.set("repartition: min rows per proc", 2000);
  Teuchos::ParameterList repartition;
  repartition.set("repartition: enable", true);
  Teuchos::ParameterList ilut_coarse;
  ilut_coarse.set("coarse: type", std::string("ILUT"));
  Teuchos::ParameterList muelu_jacobi;  // MueLu's own smoother default (Ifpack2 relaxation = Jacobi)
  muelu_jacobi.set("smoother: type", std::string("RELAXATION"));
  muelu_jacobi.sublist("smoother: params").set("relaxation: type", std::string("Jacobi"));
  return {
      make("cg+muelu (default)", "cg", "muelu"),
      make("cg+muelu +coords repartition", "cg", "muelu", repartition, true),
      make("cg+muelu coarse KLU2", "cg", "muelu", klu2),
      make("cg+muelu KLU2 +coords repart.", "cg", "muelu", klu2_repartition, true),
      make("cg+muelu coarse ILUT", "cg", "muelu", ilut_coarse),
      make("cg+muelu Jacobi smoother", "cg", "muelu", muelu_jacobi),
      make("cg+ifpack2_relaxation", "cg", "ifpack2_relaxation"),
      make("cg+ifpack2_ilut", "cg", "ifpack2_ilut"),
      make("cg+none", "cg", "none"),
      make("gmres+muelu", "gmres", "muelu"),
      make("gmres+muelu coarse KLU2", "gmres", "muelu", klu2),
      make("gmres+ifpack2_ilut", "gmres", "ifpack2_ilut"),
      make("bicgstab+ifpack2_ilut", "bicgstab", "ifpack2_ilut"),
      make("bicgstab+muelu", "bicgstab", "muelu"),
  };
}

struct Sample {
  int iterations = 0;
  double residual = 0, setup = 0, total = 0;
  bool converged = true;
};

std::string cell(const Sample& s) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%4d%s %7.4f %7.4f", s.iterations, s.converged ? " " : "!", s.setup, s.total);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  ispg::Runtime runtime(&argc, &argv);
  std::vector<int> sizes{20, 40};
  if (argc > 1) {
    sizes.clear();
    std::stringstream list(argv[1]);
    std::string item;
    while (std::getline(list, item, ',')) sizes.push_back(std::stoi(item));
  }
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  const Conductivity unit = [](const ispg::Vec3&) { return 1.0; };
  const Conductivity refills[2] = {
      [](const ispg::Vec3& p) { return 1.0 + 0.5 * std::sin(3 * p[0] + 2 * p[1]) * std::cos(5 * p[2]); },
      [](const ispg::Vec3& p) { return 1.0 + 0.5 * std::sin(3 * p[0] + 2 * p[1] + 1.0) * std::cos(5 * p[2]); }};

  if (rank == 0) {
    std::printf("# bench_solver_iterations: %d rank(s); tolerance 1e-8 on ||b-Ax||/||b||, x0 = 0, b = A u for a smooth u\n", ranks);
    std::printf("# columns: iterations ('!' = not converged within 400), setup s, total s (max over ranks)\n");
    std::printf("%-6s %-32s | %-22s | %-22s | %-22s\n", "n^3", "configuration", "first solve",
                "refill, reuse on", "refill, reuse off");
  }
  for (int n : sizes) {
    const Grid g(n);
    std::vector<ispg::Vec3> positions;
    for (long long node : g.owned_nodes) positions.push_back(g.position(node));
    {
      // Assembly cost: graph build (pattern, owner checks, Export plan) and one value refill
      // (zero, local sums, Export-ADD, fillComplete) through add() and through add_local(),
      // best of 3 refills, max over ranks. The conductivity is a constant here so that the
      // figures are the matrix's, not std::sin's.
      DistributedMatrix A(MPI_COMM_WORLD, g.owned_ids);
      const LocalNumbering local(g);
      double t0 = MPI_Wtime();
      declare_pattern(g, A);
      double t1 = MPI_Wtime();
      A.set_local_ids(local.ids);
      double by_id = 1e30, by_local = 1e30;
      for (int repeat = 0; repeat < 3; ++repeat) {
        double a = MPI_Wtime();
        assemble(g, A, unit);
        double b = MPI_Wtime();
        assemble_local(g, local, A, unit);
        double c = MPI_Wtime();
        by_id = std::min(by_id, b - a);
        by_local = std::min(by_local, c - b);
      }
      double mine[3] = {t1 - t0, by_id, by_local}, times[3];
      MPI_Allreduce(mine, times, 3, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
      if (rank == 0)
        std::printf("%-6d assembly: end_pattern %.4f s; refill with add() %.4f s, with add_local() %.4f s "
                    "(%lld rows, %lld nonzeros)\n",
                    n, times[0], times[1], times[2], A.global_rows(), A.global_nonzeros());
    }
    for (const Configuration& c : configurations()) {
      Sample first, reuse_on, reuse_off;
      for (const bool reuse : {true, false}) {
        Teuchos::ParameterList p = c.params;
        p.set("reuse_preconditioner", reuse);
        ispg::LinearSolver solver(c.label, p);
        if (c.coordinates) solver.set_coordinates(positions);
        DistributedMatrix A(MPI_COMM_WORLD, g.owned_ids);
        declare_pattern(g, A);
        for (int step = 0; step < 3; ++step) {
          assemble(g, A, step == 0 ? unit : refills[step - 1]);
          // b = A * (smooth field), so every configuration solves the same systems.
          std::vector<double> u;
          for (long long node : g.owned_nodes) {
            const ispg::Vec3 x = g.position(node);
            u.push_back(std::exp(x[0]) * std::sin(M_PI * x[1]) * std::cos(x[2]));
          }
          const std::vector<double> b = A.apply(u);
          std::vector<double> x(b.size(), 0.0);
          const ispg::SolveReport r = solver.solve(A, b, x);
          Sample s{r.iterations, r.relative_residual, r.setup_seconds, r.seconds, r.converged};
          if (step == 0) {
            if (reuse) first = s;
            continue;
          }
          Sample& acc = reuse ? reuse_on : reuse_off;
          acc.iterations += s.iterations;
          acc.setup += s.setup / 2;
          acc.total += s.total / 2;
          acc.converged = acc.converged && s.converged;
        }
      }
      reuse_on.iterations = (reuse_on.iterations + 1) / 2;
      reuse_off.iterations = (reuse_off.iterations + 1) / 2;
      if (rank == 0) {
        std::printf("%-6d %-32s | %s | %s | %s\n", n, c.label.c_str(), cell(first).c_str(), cell(reuse_on).c_str(),
                    cell(reuse_off).c_str());
        std::fflush(stdout);
      }
    }
  }
  return 0;
}
