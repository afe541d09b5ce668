// Cost of MLS shape functions per evaluation point (nodal integration: the particles
// themselves), for the two bases, two kernels and derivative orders 1 and 2, on an n^3
// lattice (default 30^3). The candidate search is a simple cell binning of its own, so the
// figure is the shape-function cost alone. A "virtual" row repeats a case through a kernel
// type the framework does not know, i.e. with one virtual call per node pair, to show what
// the inlined dispatch saves.
//
//   bench_shape_function_cost [n=30] [repetitions=5]
#include <algorithm>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "framework/kernels/kernel_factory.hpp"
#include "framework/shape/mls_shape_functions.hpp"

namespace {

using ispg::Vec3;

/// Nodes whose support contains each point: bin the nodes in cells of the largest support
/// radius and test the 27 surrounding cells.
ispg::NeighbourList find_candidates(const ispg::Kernel& kernel, const std::vector<Vec3>& nodes,
                                    const std::vector<Vec3>& support) {
  Vec3 lo = nodes[0], hi = nodes[0];
  double cell = 0.0;
  for (std::size_t j = 0; j < nodes.size(); ++j) {
    lo = lo.cwiseMin(nodes[j]);
    hi = hi.cwiseMax(nodes[j]);
    cell = std::max(cell, support[j].maxCoeff());
  }
  int dims[3];
  for (int i = 0; i < 3; ++i) dims[i] = static_cast<int>((hi[i] - lo[i]) / cell) + 1;
  auto cell_of = [&](const Vec3& x, int i) { return std::min(dims[i] - 1, static_cast<int>((x[i] - lo[i]) / cell)); };
  std::vector<int> start(static_cast<std::size_t>(dims[0] * dims[1] * dims[2]) + 1, 0), order(nodes.size());
  auto index = [&](int i, int j, int k) { return (k * dims[1] + j) * dims[0] + i; };
  for (const Vec3& x : nodes) ++start[index(cell_of(x, 0), cell_of(x, 1), cell_of(x, 2)) + 1];
  for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (int j = 0; j < static_cast<int>(nodes.size()); ++j)
    order[fill[index(cell_of(nodes[j], 0), cell_of(nodes[j], 1), cell_of(nodes[j], 2))]++] = j;

  ispg::NeighbourList list;
  list.offsets.reserve(nodes.size() + 1);
  for (const Vec3& x : nodes) {
    const int ci = cell_of(x, 0), cj = cell_of(x, 1), ck = cell_of(x, 2);
    for (int k = std::max(0, ck - 1); k <= std::min(dims[2] - 1, ck + 1); ++k)
      for (int j = std::max(0, cj - 1); j <= std::min(dims[1] - 1, cj + 1); ++j)
        for (int i = std::max(0, ci - 1); i <= std::min(dims[0] - 1, ci + 1); ++i)
          for (int s = start[index(i, j, k)]; s < start[index(i, j, k) + 1]; ++s)
            if (kernel.in_support(x - nodes[order[s]], support[order[s]])) list.neighbours.push_back(order[s]);
    list.offsets.push_back(static_cast<int>(list.neighbours.size()));
  }
  return list;
}

/// Forwards to another kernel through the virtual interface only.
class VirtualOnlyKernel final : public ispg::Kernel {
 public:
  explicit VirtualOnlyKernel(std::unique_ptr<ispg::Kernel> inner) : inner_(std::move(inner)) {}
  std::string name() const override { return inner_->name() + " (virtual)"; }
  bool box_support() const override { return inner_->box_support(); }
  int continuity() const override { return inner_->continuity(); }
  double value(const Vec3& r, const Vec3& a) const override { return inner_->value(r, a); }
  ispg::KernelDerivatives evaluate(const Vec3& r, const Vec3& a, int order) const override {
    return inner_->evaluate(r, a, order);
  }

 private:
  std::unique_ptr<ispg::Kernel> inner_;
};

/// Process CPU time: on a machine shared with other jobs it is steadier than wall time.
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 30;
  const int repetitions = argc > 2 ? std::atoi(argv[2]) : 5;
  const double spacing = 1.0 / n;
  std::vector<Vec3> nodes;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) nodes.push_back(spacing * Vec3(i, j, k));
  const int points = static_cast<int>(nodes.size());

  std::printf("MLS shape functions at the particles of a %d^3 lattice (%d points), best of %d runs (process CPU time)\n", n, points,
              repetitions);
  std::printf("compiler: %s\n\n", __VERSION__);
  std::printf("%-22s %-10s %8s %6s %12s %14s %12s\n", "kernel", "basis", "dilation", "order", "nbrs/point",
              "CPU us/point", "search us/pt");

  struct Case {
    std::string kernel;
    ispg::Basis basis;
    double dilation;
    bool virtual_only;
  };
  const std::vector<Case> cases{
      {"cubic_box", ispg::Basis::Linear, 1.5, false},    {"cubic_box", ispg::Basis::Linear, 1.5, true},
      {"cubic_sphere", ispg::Basis::Linear, 1.5, false}, {"cubic_box", ispg::Basis::Quadratic, 2.2, false},
      {"cubic_box", ispg::Basis::Quadratic, 2.2, true},  {"cubic_sphere", ispg::Basis::Quadratic, 2.2, false},
  };
  for (const Case& c : cases) {
    std::unique_ptr<ispg::Kernel> kernel = ispg::make_kernel(c.kernel);
    if (c.virtual_only) kernel = std::make_unique<VirtualOnlyKernel>(std::move(kernel));
    const std::vector<Vec3> support(nodes.size(), Vec3::Constant(c.dilation * spacing));
    const double search_start = cpu_seconds();
    const ispg::NeighbourList candidates = find_candidates(*kernel, nodes, support);
    const double search = cpu_seconds() - search_start;
    for (int order : {1, 2}) {
      const ispg::MlsShapeFunctions mls(*kernel, {c.basis, order, 1e-10});
      ispg::ShapeFunctionTable table;
      double best = 1e300;
      for (int r = 0; r < repetitions; ++r) {
        const double start = cpu_seconds();
        mls.compute(nodes, support, nodes, candidates, table);
        best = std::min(best, cpu_seconds() - start);
      }
      std::printf("%-22s %-10s %8.2f %6d %12.1f %14.3f %12.3f\n", kernel->name().c_str(),
                  ispg::basis_name(c.basis).c_str(), c.dilation, order,
                  static_cast<double>(candidates.num_entries()) / points, 1e6 * best / points, 1e6 * search / points);
    }
  }
  return 0;
}
