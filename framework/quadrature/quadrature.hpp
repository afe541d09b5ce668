#pragma once
// Quadrature of the Galerkin weak forms (Eqs. 15-21 and 28): a rule hands out, per
// integration point K, its weight, position, and the shape-function data used there
// (nodes, values Psi_J(x_K) and gradients). For direct nodal integration (DNI) the
// gradients are the MLS gradients at the particle; a stabilized conforming nodal
// integration (SCNI, Chen et al. 2001) would hand out gradients smoothed over a cell
// around the particle instead, through the same rule.
#include <string>
#include <vector>

#include "framework/core/types.hpp"
#include "framework/shape/shape_function_table.hpp"

namespace ispg {

/// What a quadrature may use. Pointers, so that schemes needing more (cell geometry, the
/// MLS evaluator for points on cell boundaries) can get fields added without breaking callers.
struct QuadratureInput {
  const std::vector<Vec3>* positions = nullptr;  ///< local particles (owned first, then ghosts)
  const std::vector<double>* volumes = nullptr;  ///< particle volumes, same indexing
  /// The particles [0, num_points) are integrated over: on one rank, its owned particles.
  int num_points = 0;
  /// MLS table evaluated at the particles: row p belongs to particle p; order >= 1.
  const ShapeFunctionTable* particle_shape = nullptr;
};

class QuadratureRule {
 public:
  std::vector<Vec3> point;           ///< integration point positions
  std::vector<double> weight;        ///< weights (volumes)
  std::vector<LocalIndex> particle;  ///< particle each point belongs to

  int num_points() const { return static_cast<int>(weight.size()); }
  /// Shape data at the points: row K of shape() belongs to point K (the table may have
  /// more rows, e.g. at ghosts, which the rule ignores).
  const ShapeFunctionTable& shape() const { return borrowed_ ? *borrowed_ : owned_; }
  /// Uses an existing table without copying it; it must outlive the rule's use.
  void borrow_shape(const ShapeFunctionTable& table) { borrowed_ = &table; }
  /// A table of the rule's own, e.g. with smoothed gradients.
  ShapeFunctionTable& own_shape() {
    borrowed_ = nullptr;
    return owned_;
  }

 private:
  const ShapeFunctionTable* borrowed_ = nullptr;
  ShapeFunctionTable owned_;
};

class Quadrature {
 public:
  virtual ~Quadrature();
  virtual std::string name() const = 0;
  /// Builds the rule for the current particle configuration; throws ispg::Error on
  /// inconsistent input.
  virtual void build(const QuadratureInput& input, QuadratureRule& rule) const = 0;
};

}  // namespace ispg
