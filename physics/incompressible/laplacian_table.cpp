#include "physics/incompressible/laplacian_table.hpp"

#include "framework/core/error.hpp"
#include "framework/discretization/discretization.hpp"
#include "framework/parallel/collective_error.hpp"
#include "framework/run/simulation.hpp"
#include "framework/shape/mls_shape_functions.hpp"

namespace ispg {

const ShapeFunctionTable& LaplacianTable::build(Simulation& sim, const std::vector<char>& interior) {
  auto& ps = sim.particles();
  auto& disc = sim.discretization();
  const Basis basis = disc.default_basis();
  const ShapeFunctionTable& shape = disc.shape_functions(ps, basis, 2);
  if (!quadratic_ || basis == Basis::Quadratic) return shape;

  const int n = ps.num_owned();
  const NeighbourList& wide = disc.neighbours(Basis::Quadratic);
  // Quadratic functions at the interior particles only.
  std::vector<Vec3> points;
  std::vector<GlobalId> ids;
  NeighbourList rows;
  for (int p = 0; p < n; ++p) {
    if (!interior[p]) continue;
    points.push_back(ps.position()[p]);
    ids.push_back(ps.global_id()[p]);
    rows.neighbours.insert(rows.neighbours.end(), wide.neighbours.begin() + wide.begin(p),
                           wide.neighbours.begin() + wide.end(p));
    rows.offsets.push_back(static_cast<int>(rows.neighbours.size()));
  }
  ShapeFunctionTable quad;
  // A point whose quadratic neighbourhood stays degenerate (a particle squeezed against
  // the floor layer, two planes of nodes being a quadric) falls back below to the shape
  // table's own (linear-basis) Hessian, the paper's Laplacian, rather than to Shepard.
  MlsShapeFunctions mls(disc.kernel(), disc.shape_function_settings(Basis::Quadratic, 2));
  run_on_every_rank([&] { mls.compute(ps.position(), disc.node_support(Basis::Quadratic), points, rows, quad, &ids); },
                    sim.comm());
  disc.count_grown_supports(mls.grown_points());
  const std::vector<int>& degenerate = mls.shepard_point_list();
  std::size_t next_degenerate = 0;

  // Merge: every row takes the wide candidate list; interior rows the quadratic entries,
  // the others the shape table's entries at their nodes (zero elsewhere).
  ShapeFunctionTable& m = merged_;
  m = ShapeFunctionTable{};
  m.order = 2;
  m.num_nodes = shape.num_nodes;
  m.basis = Basis::Quadratic;
  const std::size_t total = wide.num_entries();
  m.nodes.reserve(total);
  m.value.reserve(total);
  m.gradient.reserve(total);
  m.hessian.reserve(total);
  int q = 0;
  for (int p = 0; p < n; ++p) {
    const bool quadratic = interior[p] && !(next_degenerate < degenerate.size() && degenerate[next_degenerate] == q);
    if (interior[p] && !quadratic) {
      ++next_degenerate;
      ++q;
    }
    if (quadratic) {
      for (int k = quad.begin(q); k < quad.end(q); ++k) {
        m.nodes.push_back(quad.nodes[k]);
        m.value.push_back(quad.value[k]);
        m.gradient.push_back(quad.gradient[k]);
        m.hessian.push_back(quad.hessian[k]);
      }
      ++q;
    } else {
      int a = shape.begin(p);
      for (int k = wide.begin(p); k < wide.end(p); ++k) {
        const LocalIndex J = wide.neighbours[k];
        m.nodes.push_back(J);
        const bool here = a < shape.end(p) && shape.nodes[a] == J;
        m.value.push_back(here ? shape.value[a] : 0.0);
        m.gradient.push_back(here ? shape.gradient[a] : Vec3(Vec3::Zero()));
        m.hessian.push_back(here ? shape.hessian[a] : Mat3(Mat3::Zero()));
        if (here) ++a;
      }
      if (a != shape.end(p))
        throw Error("LaplacianTable: the shape table's row " + std::to_string(p) +
                    " is not an ordered subset of the neighbour list");
    }
    m.offsets.push_back(static_cast<int>(m.nodes.size()));
  }
  return m;
}

}  // namespace ispg
