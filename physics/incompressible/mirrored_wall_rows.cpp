#include "physics/incompressible/mirrored_wall_rows.hpp"

#include <cmath>
#include <string>

#include "framework/discretization/discretization.hpp"
#include "framework/parallel/collective_error.hpp"
#include "framework/run/simulation.hpp"
#include "framework/shape/mls_shape_functions.hpp"
#include "physics/walls/walls_module.hpp"

namespace ispg {

namespace {
// Planes this close to parallel with the same offset are one plane (two walls through it).
constexpr double kSamePlane = 1e-9;
// Images across two planes are made only when the planes are perpendicular to this
// tolerance (a box's edges and corners): across oblique planes the composed reflection is
// a rotation whose images land in the fluid.
constexpr double kPerpendicular = 1e-6;

struct Reflection {
  std::vector<int> planes;  // indices into the particle's plane list
};

// The reflections to image with: every plane, and every set of two or three mutually
// perpendicular planes.
std::vector<Reflection> reflections_of(const std::vector<WallPlane>& planes) {
  std::vector<Reflection> out;
  const int m = static_cast<int>(planes.size());
  const auto perpendicular = [&](int a, int b) {
    return std::abs(planes[a].normal.dot(planes[b].normal)) < kPerpendicular;
  };
  for (int a = 0; a < m; ++a) {
    out.push_back({{a}});
    for (int b = a + 1; b < m; ++b) {
      if (!perpendicular(a, b)) continue;
      out.push_back({{a, b}});
      for (int c = b + 1; c < m; ++c)
        if (perpendicular(a, c) && perpendicular(b, c)) out.push_back({{a, b, c}});
    }
  }
  return out;
}

// The image of x, and 2 sum d n over the planes crossed, d the distance of x from each
// (for perpendicular planes a reflection leaves the distances to the others unchanged).
Vec3 image_of(const Vec3& x, const std::vector<WallPlane>& planes, const Reflection& r, Vec3& shift) {
  Vec3 y = x;
  shift = Vec3::Zero();
  for (int a : r.planes) {
    const Vec3 step = 2 * (y - planes[a].point).dot(planes[a].normal) * planes[a].normal;
    y -= step;
    shift += step;
  }
  return y;
}

void drop_duplicate_planes(std::vector<WallPlane>& planes) {
  std::vector<WallPlane> kept;
  for (const WallPlane& q : planes) {
    bool duplicate = false;
    for (const WallPlane& k : kept)
      duplicate = duplicate || (k.normal.dot(q.normal) > 1 - kSamePlane &&
                                std::abs((q.point - k.point).dot(k.normal)) < kSamePlane * (1 + q.point.norm()));
    if (!duplicate) kept.push_back(q);
  }
  planes.swap(kept);
}
}  // namespace

void MirroredWallRows::build(const Simulation& sim, const ShapeFunctionTable& lap, const std::vector<char>& rows,
                             const WallsModule& walls) {
  const auto& ps = sim.particles();
  const auto& disc = sim.discretization();
  const int n = ps.num_owned();
  row_.assign(n, -1);
  term_offsets_.assign(1, 0);
  terms_.clear();
  shift_.clear();
  folded_laplacian_.assign(lap.num_entries(), 0.0);

  // The nodes: every local particle, then the images, with the supports of their originals.
  std::vector<Vec3> nodes = ps.position();
  std::vector<Vec3> support = disc.node_support(lap.basis);
  nodes.resize(ps.num_local());
  support.resize(ps.num_local());
  std::vector<Vec3> points;
  std::vector<GlobalId> ids;
  NeighbourList candidates;
  std::vector<int> row_particle;
  std::vector<int> term_entry;     // per candidate: the Laplacian table entry it folds onto
  std::vector<Vec3> term_shift;    // and its Neumann shift (2 sum_planes d n)
  std::vector<Mat3> term_normals;  // and 2 sum_planes n n^T (Term::normals)
  std::vector<WallPlane> planes;
  for (int p = 0; p < n; ++p) {
    if (!rows[p]) continue;
    const Vec3& x = ps.position()[p];
    walls.near_planes(x, support[p].maxCoeff(), planes);
    drop_duplicate_planes(planes);
    if (planes.empty()) continue;
    const std::vector<Reflection> reflections = reflections_of(planes);
    for (int k = lap.begin(p); k < lap.end(p); ++k) {
      candidates.neighbours.push_back(lap.nodes[k]);
      term_entry.push_back(k);
      term_shift.push_back(Vec3::Zero());
      term_normals.push_back(Mat3::Zero());
    }
    for (const Reflection& r : reflections)
      for (int k = lap.begin(p); k < lap.end(p); ++k) {
        const LocalIndex J = lap.nodes[k];
        Vec3 shift;
        candidates.neighbours.push_back(static_cast<LocalIndex>(nodes.size()));
        nodes.push_back(image_of(ps.position()[J], planes, r, shift));
        support.push_back(support[J]);
        term_entry.push_back(k);
        term_shift.push_back(shift);
        Mat3 normals = Mat3::Zero();
        for (int a : r.planes) normals += 2 * planes[a].normal * planes[a].normal.transpose();
        term_normals.push_back(normals);
      }
    candidates.offsets.push_back(static_cast<int>(candidates.neighbours.size()));
    points.push_back(x);
    ids.push_back(ps.global_id()[p]);
    row_particle.push_back(p);
  }

  MlsShapeFunctions mls(disc.kernel(), disc.shape_function_settings(lap.basis, 2));
  ShapeFunctionTable table;
  run_on_every_rank([&] { mls.compute(nodes, support, points, candidates, table, &ids); }, sim.comm());
  const std::vector<int>& shepard = mls.shepard_point_list();  // no second derivatives: keep Eq. 26
  std::size_t next_shepard = 0;
  long long count = 0;
  for (int q = 0; q < table.num_points(); ++q) {
    if (next_shepard < shepard.size() && shepard[next_shepard] == q) {
      ++next_shepard;
      continue;
    }
    const int p = row_particle[q];
    row_[p] = static_cast<int>(term_offsets_.size()) - 1;
    Vec3 shift = Vec3::Zero();
    for (int t = table.begin(q); t < table.end(q); ++t) {
      if (table.gradient[t].squaredNorm() == 0.0 && table.hessian[t].squaredNorm() == 0.0) continue;
      const int k = term_entry[t];
      folded_laplacian_[k] += table.hessian[t].trace();
      shift += table.hessian[t].trace() * term_shift[t];
      terms_.push_back({lap.nodes[k], table.gradient[t], term_normals[t]});
    }
    shift_.push_back(shift);
    term_offsets_.push_back(static_cast<int>(terms_.size()));
    ++count;
  }
  num_rows_ = sim.comm().sum(count);
}

Mat3 MirroredWallRows::velocity_gradient(int p, const std::vector<Vec3>& V) const {
  Mat3 L = Mat3::Zero();
  const int r = row_[p];
  for (int t = term_offsets_[r]; t < term_offsets_[r + 1]; ++t) {
    const Term& term = terms_[t];
    // The image's velocity: V_J with its normal parts reflected about the wall's, V_p's.
    L += (V[term.node] + term.normals * (V[p] - V[term.node])) * term.gradient.transpose();
  }
  return L;
}

}  // namespace ispg
