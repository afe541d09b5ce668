#include "framework/discretization/discretization.hpp"

#include <Teuchos_Array.hpp>

#include <algorithm>

#include "framework/core/error.hpp"
#include "framework/kernels/kernel.hpp"
#include "framework/kernels/kernel_factory.hpp"
#include "framework/neighbours/cell_sort.hpp"
#include "framework/neighbours/neighbour_search.hpp"
#include "framework/parallel/collective_error.hpp"
#include "framework/parallel/halo.hpp"
#include "framework/parallel/migration.hpp"
#include "framework/parallel/partition.hpp"
#include "framework/parallel/periodic_box.hpp"
#include "framework/particles/particle_set.hpp"
#include "framework/shape/mls_shape_functions.hpp"

namespace ispg {

namespace {

Vec3 vec(const Teuchos::ParameterList& p, const std::string& key) {
  const auto& a = p.get<Teuchos::Array<double>>(key);
  return Vec3(a[0], a[1], a[2]);
}

std::array<bool, 3> periodic_axes(const Teuchos::ParameterList& domain) {
  std::array<bool, 3> axes{{false, false, false}};
  for (const auto& a : domain.get<Teuchos::Array<std::string>>("periodic")) axes[a[0] - 'x'] = true;
  return axes;
}

}  // namespace

Discretization::Discretization(const Teuchos::ParameterList& d, const Teuchos::ParameterList& domain,
                               const Communicator& comm)
    : comm_(comm),
      kernel_(make_kernel(d.get<std::string>("kernel"))),
      dilation_(vec(d, "dilation")),
      basis_(parse_basis(d.get<std::string>("basis"))),
      skin_(d.get<double>("neighbour_skin")),
      sort_interval_(d.get<int>("sort_interval")),
      min_rcond_(d.get<double>("min_reciprocal_condition")),
      quadratic_min_rcond_(d.get<double>("quadratic_min_reciprocal_condition")),
      max_growth_(d.get<double>("max_support_growth")),
      shepard_fallback_(d.get<bool>("shepard_fallback")),
      reduced_basis_fallback_(d.get<bool>("reduced_basis_fallback")),
      periodic_(std::make_unique<PeriodicBox>(vec(domain, "min"), vec(domain, "max"), periodic_axes(domain))),
      partition_(std::make_unique<Partition>()),
      halo_(std::make_unique<Halo>()),
      quadratic_dilation_(vec(d, "quadratic_dilation")) {
  const bool given = quadratic_dilation_.minCoeff() > 0;
  if (!given && quadratic_dilation_.maxCoeff() > 0)
    throw InputError("discretization.quadratic_dilation: give all three components (> 0) or none (0)");
  separate_quadratic_ = given && quadratic_dilation_ != dilation_;
  if (!separate_quadratic_) quadratic_dilation_ = dilation_;
}

Discretization::~Discretization() = default;

const NeighbourList& Discretization::neighbours() const { return search_->list(); }

const NeighbourList& Discretization::neighbours(Basis basis) const {
  if (basis == Basis::Linear) return filter_linear_ ? linear_neighbours_ : search_->list();
  // Quadratic tables on the linear support (no separate dilation) use the filtered list too.
  return filter_linear_ && !separate_quadratic_ ? linear_neighbours_ : search_->list();
}

const std::vector<Vec3>& Discretization::node_support(Basis basis) const {
  return separate_quadratic_ && basis == Basis::Quadratic ? quadratic_support_ : node_support_;
}

void Discretization::initialise(ParticleSet& ps) {
  periodic_->wrap_owned(ps);
  *partition_ = Partition::compute(ps, comm_);
  migrate(ps, *partition_, comm_);
  // One search support for all particles: the largest particle spacing times the
  // dilation; each node's kernel then applies its own support (node_support()).
  double h = 0.0;
  for (int i = 0; i < ps.num_owned(); ++i) h = std::max(h, ps.spacing()[i]);
  h = comm_.max(h);
  Vec3 a = dilation_.cwiseMax(quadratic_dilation_).cwiseMax(Vec3::Constant(min_search_factor_)) * h;
  filter_linear_ = separate_quadratic_ || (a.array() > (dilation_ * h).array()).any();
  const SearchSupport support = kernel_->box_support() ? SearchSupport::box(a)
                                                       : SearchSupport{SupportShape::Ellipsoid, a};
  search_ = std::make_unique<NeighbourSearch>(support, skin_);
  rebuild(ps);
}

void Discretization::rebuild_as_restarted(ParticleSet& ps) {
  rebuilds_ = 0;
  initialise(ps);
}

void Discretization::rebuild(ParticleSet& ps) {
  // Re-sorting by cell keeps neighbours close in memory (platform.md: 6x at 1e6
  // particles); the partition is refreshed at the same time, so ranks stay balanced as
  // the fluid moves.
  if (rebuilds_ % sort_interval_ == 0) {
    if (rebuilds_ > 0) {
      *partition_ = Partition::compute(ps, comm_);
      migrate(ps, *partition_, comm_);
    }
    ps.permute_owned(cell_sort_order(ps, search_->search_support().radius.maxCoeff()));
  }
  ++rebuilds_;
  // The ghosts must cover the searched support in every direction: for a box support
  // that is its corner distance (reach), not its largest half-width.
  *halo_ = Halo::build(ps, search_->search_support().reach(), *periodic_, comm_);
  compute_node_support(ps);
  search_->build(ps);
  if (filter_linear_) filter_linear_neighbours(ps);
  ++pattern_version_;
  tables_.clear();
}

void Discretization::update(ParticleSet& ps) {
  periodic_->wrap_owned(ps);
  if (search_->needs_rebuild(ps, comm_)) {
    migrate(ps, *partition_, comm_);
    rebuild(ps);
    return;
  }
  halo_->update(ps, {ps.find_field("position")});
  tables_.clear();
}

void Discretization::compute_node_support(const ParticleSet& ps) {
  node_support_.resize(ps.num_local());
  for (int i = 0; i < ps.num_local(); ++i) node_support_[i] = dilation_ * ps.spacing()[i];
  quadratic_support_.resize(ps.num_local());
  for (int i = 0; i < ps.num_local(); ++i) quadratic_support_[i] = quadratic_dilation_ * ps.spacing()[i];
}

// Keeps the candidates that can enter the linear support before the next rebuild. A
// rebuild comes once a particle moved half the skin of the (wider) search support, so two
// particles approach by at most skin * search radius: node J stays for point p when x_J
// lies within J's linear support plus that margin around x_p.
void Discretization::filter_linear_neighbours(const ParticleSet& ps) {
  const NeighbourList& wide = search_->list();
  const bool box = kernel_->box_support();
  const Vec3 margin = search_->skin() * search_->support().radius;
  linear_neighbours_.offsets.assign(1, 0);
  linear_neighbours_.neighbours.clear();
  for (int p = 0; p < wide.num_points(); ++p) {
    for (int k = wide.begin(p); k < wide.end(p); ++k) {
      const LocalIndex J = wide.neighbours[k];
      const Vec3 q = ((ps.position()[J] - ps.position()[p]).array() / (node_support_[J] + margin).array()).matrix();
      const bool inside = box ? q.cwiseAbs().maxCoeff() < 1.0 : q.squaredNorm() < 1.0;
      if (inside) linear_neighbours_.neighbours.push_back(J);
    }
    linear_neighbours_.offsets.push_back(static_cast<int>(linear_neighbours_.neighbours.size()));
  }
}

const ShapeFunctionTable& Discretization::shape_functions(const ParticleSet& ps, Basis basis, int order) {
  // A table of higher order holds the lower derivatives too.
  for (int o = order; o <= 2; ++o) {
    auto it = tables_.find(static_cast<int>(basis) * 10 + o);
    if (it != tables_.end()) return it->second;
  }
  const int n = ps.num_owned();
  const std::vector<Vec3> points(ps.position().begin(), ps.position().begin() + n);
  const std::vector<GlobalId> ids(ps.global_id().begin(), ps.global_id().begin() + n);
  MlsShapeFunctions mls(*kernel_, shape_function_settings(basis, order));
  auto& table = tables_[static_cast<int>(basis) * 10 + order];
  // A degenerate neighbourhood is found by one rank; every rank takes part in the check so
  // that none is left waiting in the next collective call (all throw the same message).
  run_on_every_rank(
      [&] {
        std::vector<Vec3> planes;
        if (reduced_basis_normals_ >= 0 && reduced_basis_fallback_) {
          const auto& normal = ps.vector(VectorFieldId{reduced_basis_normals_});
          planes.assign(normal.begin(), normal.begin() + n);
        }
        mls.compute(ps.position(), node_support(basis), points, neighbours(basis), table, &ids,
                    planes.empty() ? nullptr : &planes);
      },
      comm_);
  grown_supports_ += mls.grown_points();
  shepard_rows_ += mls.shepard_points();
  reduced_basis_rows_ += mls.reduced_basis_points();
  return table;
}

void Discretization::update_ghosts(ParticleSet& ps, const std::vector<int>& fields) { halo_->update(ps, fields); }

void Discretization::reverse_add(ParticleSet& ps, const std::vector<int>& fields) { halo_->reverse_add(ps, fields); }

}  // namespace ispg
