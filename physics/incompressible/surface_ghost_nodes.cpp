#include "physics/incompressible/surface_ghost_nodes.hpp"

#include <cmath>

#include "framework/discretization/discretization.hpp"
#include "framework/parallel/collective_error.hpp"
#include "framework/run/simulation.hpp"
#include "framework/shape/apply_shape_functions.hpp"
#include "framework/shape/mls_shape_functions.hpp"

namespace ispg {

namespace {
// The table of `basis` to `order` at the owned particles, on row p of `base` followed by
// the ghosts of its nodes (header). Rows without a ghost among their candidates are
// copied from `base`; a computed row that is degenerate (Shepard, or values that do not
// sum to one) is copied too, with zero ghost entries, and marked not completed.
void complete_table(Simulation& sim, const ShapeFunctionTable& base, Basis basis, int order,
                    const std::vector<Vec3>& node_position, const std::vector<Vec3>& node_support,
                    const std::vector<int>& ghost_of, int num_local, int num_ghosts, ShapeFunctionTable& out,
                    std::vector<char>& completed) {
  auto& ps = sim.particles();
  auto& disc = sim.discretization();
  const int n = ps.num_owned();
  std::vector<int> computed(n, -1);
  std::vector<Vec3> at;
  std::vector<GlobalId> ids;
  NeighbourList rows;
  for (int p = 0; p < n; ++p) {
    const std::size_t first = rows.neighbours.size();
    for (int k = base.begin(p); k < base.end(p); ++k) rows.neighbours.push_back(base.nodes[k]);
    bool ghosts = false;
    for (int k = base.begin(p); k < base.end(p); ++k) {
      const int g = ghost_of[base.nodes[k]];
      if (g < 0) continue;
      rows.neighbours.push_back(num_local + g);
      ghosts = true;
    }
    if (!ghosts) {
      rows.neighbours.resize(first);
      continue;
    }
    computed[p] = static_cast<int>(at.size());
    at.push_back(ps.position()[p]);
    ids.push_back(ps.global_id()[p]);
    rows.offsets.push_back(static_cast<int>(rows.neighbours.size()));
  }
  ShapeFunctionSettings settings = disc.shape_function_settings(basis, order);
  settings.shepard_fallback = true;  // marks the degenerate rows instead of stopping the run
  settings.reduced_basis_fallback = false;
  MlsShapeFunctions mls(disc.kernel(), settings);
  ShapeFunctionTable table;
  run_on_every_rank([&] { mls.compute(node_position, node_support, at, rows, table, &ids); }, sim.comm());
  std::vector<char> good(at.size(), 1);
  for (int q : mls.shepard_point_list()) good[q] = 0;
  for (int q = 0; q < static_cast<int>(at.size()); ++q)
    if (!reproduces_constants(table, q)) good[q] = 0;

  out = ShapeFunctionTable{};
  out.order = order;
  out.basis = basis;
  out.num_nodes = num_local + num_ghosts;
  completed.assign(n, 1);
  const auto push = [&](int node, double value, const Vec3& gradient, const Mat3& hessian) {
    out.nodes.push_back(node);
    out.value.push_back(value);
    if (order >= 1) out.gradient.push_back(gradient);
    if (order >= 2) out.hessian.push_back(hessian);
  };
  for (int p = 0; p < n; ++p) {
    const int q = computed[p];
    if (q >= 0 && good[q]) {
      for (int k = table.begin(q); k < table.end(q); ++k)
        push(table.nodes[k], table.value[k], order >= 1 ? table.gradient[k] : Vec3::Zero(),
             order >= 2 ? table.hessian[k] : Mat3::Zero());
    } else {
      for (int k = base.begin(p); k < base.end(p); ++k)
        push(base.nodes[k], base.value[k], order >= 1 ? base.gradient[k] : Vec3::Zero(),
             order >= 2 ? base.hessian[k] : Mat3::Zero());
      if (q >= 0) {
        completed[p] = 0;
        for (int k = table.begin(q) + (base.end(p) - base.begin(p)); k < table.end(q); ++k)
          push(table.nodes[k], 0.0, Vec3::Zero(), Mat3::Zero());
      }
    }
    out.offsets.push_back(static_cast<int>(out.nodes.size()));
  }
}
}  // namespace

void SurfaceGhostNodes::build(Simulation& sim, const ShapeFunctionTable& laplacian, const std::vector<Vec3>& normal) {
  auto& ps = sim.particles();
  auto& disc = sim.discretization();
  num_local_ = ps.num_local();
  owner_.clear();
  ghost_of_.assign(num_local_, -1);
  long long owned_ghosts = 0;
  for (int p = 0; p < num_local_; ++p) {
    const auto flags = ps.flags()[p];
    if (!(flags & kFreeSurface) || (flags & kWallContact) || normal[p].squaredNorm() == 0) continue;
    ghost_of_[p] = static_cast<int>(owner_.size());
    owner_.push_back(p);
    owned_ghosts += p < ps.num_owned();
  }
  global_count_ = sim.comm().sum(owned_ghosts);

  std::vector<Vec3> position(ps.position().begin(), ps.position().begin() + num_local_);
  for (int p : owner_) position.push_back(ps.position()[p] + offset_ * ps.spacing()[p] * normal[p]);
  const auto supports = [&](Basis basis) {
    const auto& local = disc.node_support(basis);
    std::vector<Vec3> s(local.begin(), local.begin() + num_local_);
    for (int p : owner_) s.push_back(local[p]);
    return s;
  };
  std::vector<char> lap_completed, shape_completed;
  complete_table(sim, laplacian, laplacian.basis, 2, position, supports(laplacian.basis), ghost_of_, num_local_,
                 num_ghosts(), laplacian_, lap_completed);
  const ShapeFunctionTable& shape = disc.shape_functions(ps, 1);
  complete_table(sim, shape, shape.basis, 1, position, supports(shape.basis), ghost_of_, num_local_, num_ghosts(),
                 shape_, shape_completed);
  completed_.assign(ps.num_owned(), 0);
  for (int p = 0; p < ps.num_owned(); ++p) completed_[p] = lap_completed[p] && shape_completed[p];
}

std::vector<double> SurfaceGhostNodes::owner_values(const std::vector<double>& local) const {
  std::vector<double> out(owner_.size());
  for (std::size_t g = 0; g < owner_.size(); ++g) out[g] = local[owner_[g]];
  return out;
}

}  // namespace ispg
