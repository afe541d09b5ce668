#pragma once
// Applies a shape-function table row to a nodal field: u^h(x_p) = sum_J Psi_J(x_p) u_J
// (Eq. 14) and its derivatives. `nodal` has one entry per node the table was built on
// (table.num_nodes: owned and ghost particles). Derivatives need a table computed to that
// order; otherwise ispg::Error says which order is missing.
#include <vector>

#include "framework/core/types.hpp"
#include "framework/shape/shape_function_table.hpp"

namespace ispg {

// --- scalar fields ------------------------------------------------------------------
double interpolate(const ShapeFunctionTable& table, int p, const std::vector<double>& nodal);
Vec3 gradient(const ShapeFunctionTable& table, int p, const std::vector<double>& nodal);
Mat3 hessian(const ShapeFunctionTable& table, int p, const std::vector<double>& nodal);
double laplacian(const ShapeFunctionTable& table, int p, const std::vector<double>& nodal);

// --- vector fields ------------------------------------------------------------------
Vec3 interpolate(const ShapeFunctionTable& table, int p, const std::vector<Vec3>& nodal);
/// Velocity gradient L(i, j) = d u_i / d x_j.
Mat3 gradient(const ShapeFunctionTable& table, int p, const std::vector<Vec3>& nodal);
double divergence(const ShapeFunctionTable& table, int p, const std::vector<Vec3>& nodal);
/// Component-wise Laplacian.
Vec3 laplacian(const ShapeFunctionTable& table, int p, const std::vector<Vec3>& nodal);

// --- row checks ---------------------------------------------------------------------
/// True if row p's values are finite and sum to one within `tolerance` (the partition of
/// unity every MLS row with a constant in its basis has; a row that misses it comes from a
/// degenerate moment matrix).
bool reproduces_constants(const ShapeFunctionTable& table, int p, double tolerance = 1e-6);

}  // namespace ispg
