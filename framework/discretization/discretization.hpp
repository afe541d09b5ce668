#pragma once
// The particle discretization of one run: the distribution of particles over ranks
// (partition, migration, ghost halo with periodic images), neighbour lists with a Verlet
// skin, and MLS shape-function tables at the owned particles (the nodal integration
// points of the paper's direct nodal integration, Sec. 3.2).
//
// Data path: positions change in the Move stage -> update() wraps periodic axes and,
// when a particle moved more than half the skin, migrates, re-sorts every
// sort_interval rebuilds, rebuilds the halo and the neighbour lists (a new pattern
// version); otherwise it only refreshes the ghosts' positions. Shape-function tables are
// recomputed lazily, for the basis and derivative order a module asks for.
#include <Teuchos_ParameterList.hpp>

#include <algorithm>
#include <map>
#include <memory>
#include <vector>

#include "framework/core/types.hpp"
#include "framework/neighbours/neighbour_list.hpp"
#include "framework/parallel/communicator.hpp"
#include "framework/shape/basis.hpp"
#include "framework/shape/mls_shape_functions.hpp"
#include "framework/shape/shape_function_table.hpp"

namespace ispg {

class Kernel;
class Halo;
class ParticleSet;
class NeighbourSearch;
class Partition;
class PeriodicBox;

class Discretization {
 public:
  /// `discretization` and `domain` are the validated case sections of those names.
  Discretization(const Teuchos::ParameterList& discretization, const Teuchos::ParameterList& domain,
                 const Communicator& comm);
  ~Discretization();

  /// Asks that the neighbour lists reach at least `factor` particle spacings (before
  /// initialise(); modules call it from their constructors, e.g. for a free-surface test
  /// with a radius of its own). The shape-function tables keep their own supports.
  void require_search_radius(double factor) { min_search_factor_ = std::max(min_search_factor_, factor); }
  /// The case's MLS settings for tables of `basis` up to derivative `order`: its
  /// ill-conditioning threshold (case_schema.cpp says why there are two), support growth
  /// and fallbacks.
  ShapeFunctionSettings shape_function_settings(Basis basis, int order) const {
    return ShapeFunctionSettings{basis,       order, basis == Basis::Quadratic ? quadratic_min_rcond_ : min_rcond_,
                                 max_growth_, shepard_fallback_, reduced_basis_fallback_};
  }
  /// Table rows (over all tables computed so far on this rank) whose support had to grow
  /// because the neighbourhood was degenerate (discretization.max_support_growth).
  long grown_supports() const { return grown_supports_; }
  /// Shape-function rows computed so far as Shepard functions because the neighbourhood
  /// stayed degenerate on the largest support (discretization.shepard_fallback).
  long shepard_rows() const { return shepard_rows_; }
  /// Rows computed so far in a reduced linear basis (discretization.reduced_basis_fallback).
  long reduced_basis_rows() const { return reduced_basis_rows_; }
  void count_grown_supports(int n) { grown_supports_ += n; }
  /// A per-particle vector field (unit or zero) whose nonzero entries name the plane a
  /// degenerate particle's reduced basis tries first (the walls module: the wall normal).
  void set_reduced_basis_normals(int vector_field_index) { reduced_basis_normals_ = vector_field_index; }
  /// Distributes freshly created (or restarted) particles and builds everything. Collective.
  void initialise(ParticleSet& particles);
  /// Rebuilds everything as initialise() does for a restart from a checkpoint of the
  /// current state (partition, cell sort, halo, neighbour lists, with the sort cadence
  /// counted from here), so the run goes on exactly as a restart from it would. Collective.
  void rebuild_as_restarted(ParticleSet& particles);
  /// Brings the discretization up to date after the particles moved. Collective.
  void update(ParticleSet& particles);
  /// Marks the shape functions stale without moving (e.g. after a restart).
  void invalidate() { tables_.clear(); }

  const Kernel& kernel() const { return *kernel_; }
  Basis default_basis() const { return basis_; }
  const Vec3& dilation() const { return dilation_; }
  /// Neighbours of the owned particles among all local particles (with the skin), over
  /// the largest support any basis uses.
  const NeighbourList& neighbours() const;
  /// The candidate list the tables of `basis` are built on: when the search reaches
  /// farther than the linear support (a separate quadratic_dilation, or a module's
  /// require_search_radius), the linear tables use the neighbours within their own support
  /// plus skin, so their operator graphs do not carry the wider reach.
  const NeighbourList& neighbours(Basis basis) const;
  /// Support radius per axis of every local particle for the tables of `basis`.
  const std::vector<Vec3>& node_support(Basis basis) const;
  /// MLS shape functions at the owned particles, of `basis` with derivatives up to
  /// `order` (0, 1, 2); computed on first request after each update and cached.
  const ShapeFunctionTable& shape_functions(const ParticleSet& particles, Basis basis, int order);
  /// The same with the case's basis.
  const ShapeFunctionTable& shape_functions(const ParticleSet& particles, int order) {
    return shape_functions(particles, basis_, order);
  }
  /// Support radius per axis of every local particle (dilation times spacing).
  const std::vector<Vec3>& node_support() const { return node_support_; }
  /// Increases whenever the neighbour lists (and so operator sparsity patterns) change.
  long pattern_version() const { return pattern_version_; }
  long rebuild_count() const { return rebuilds_; }

  /// Copies the chosen fields of owned particles to their ghosts (halo update). Collective.
  void update_ghosts(ParticleSet& particles, const std::vector<int>& fields);
  /// Adds the ghosts' values of the chosen fields into their owners. Collective.
  void reverse_add(ParticleSet& particles, const std::vector<int>& fields);

  const PeriodicBox& periodic_box() const { return *periodic_; }

 private:
  void rebuild(ParticleSet& particles);
  void compute_node_support(const ParticleSet& particles);
  void filter_linear_neighbours(const ParticleSet& particles);

  Communicator comm_;
  std::unique_ptr<Kernel> kernel_;
  Vec3 dilation_;
  Basis basis_;
  double skin_;
  int sort_interval_;
  double min_rcond_;
  double quadratic_min_rcond_;
  double max_growth_;
  bool shepard_fallback_;
  bool reduced_basis_fallback_;
  long grown_supports_ = 0;
  long shepard_rows_ = 0;
  long reduced_basis_rows_ = 0;
  int reduced_basis_normals_ = -1;  ///< vector field index, -1: none
  std::unique_ptr<PeriodicBox> periodic_;
  std::unique_ptr<Partition> partition_;
  std::unique_ptr<Halo> halo_;
  std::unique_ptr<NeighbourSearch> search_;
  std::vector<Vec3> node_support_;
  Vec3 quadratic_dilation_;
  double min_search_factor_ = 0.0;
  bool separate_quadratic_ = false;  ///< quadratic tables on their own, larger support
  bool filter_linear_ = false;       ///< the search reaches beyond the linear support
  std::vector<Vec3> quadratic_support_;
  NeighbourList linear_neighbours_;  ///< filtered from the search list when separate_quadratic_
  std::map<int, ShapeFunctionTable> tables_;  ///< key: basis * 10 + order
  long pattern_version_ = 0;
  long rebuilds_ = 0;
};

}  // namespace ispg
