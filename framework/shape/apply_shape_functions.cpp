#include "framework/shape/apply_shape_functions.hpp"

#include <cmath>
#include <string>

#include "framework/core/error.hpp"

namespace ispg {

namespace {

template <class Field>
void check(const ShapeFunctionTable& table, int p, const std::vector<Field>& nodal, int order, const char* what) {
  if (table.order < order) {
    throw Error(std::string("shape-function table: ") + what + " needs derivatives of order " +
                std::to_string(order) + ", but the table was computed to order " + std::to_string(table.order) +
                "; set derivative_order >= " + std::to_string(order));
  }
  if (static_cast<int>(nodal.size()) != table.num_nodes) {
    throw Error(std::string("shape-function table: ") + what + " got a nodal field of " +
                std::to_string(nodal.size()) + " entries; the table was built on " +
                std::to_string(table.num_nodes) + " nodes (owned and ghost particles)");
  }
  if (p < 0 || p >= table.num_points()) {
    throw Error(std::string("shape-function table: ") + what + " at point " + std::to_string(p) +
                ", valid points are 0.." + std::to_string(table.num_points() - 1));
  }
}

}  // namespace

double interpolate(const ShapeFunctionTable& table, int p, const std::vector<double>& nodal) {
  check(table, p, nodal, 0, "interpolate");
  double u = 0.0;
  for (int k = table.begin(p); k < table.end(p); ++k) u += table.value[k] * nodal[table.nodes[k]];
  return u;
}

Vec3 gradient(const ShapeFunctionTable& table, int p, const std::vector<double>& nodal) {
  check(table, p, nodal, 1, "gradient");
  Vec3 g = Vec3::Zero();
  for (int k = table.begin(p); k < table.end(p); ++k) g += nodal[table.nodes[k]] * table.gradient[k];
  return g;
}

Mat3 hessian(const ShapeFunctionTable& table, int p, const std::vector<double>& nodal) {
  check(table, p, nodal, 2, "hessian");
  Mat3 h = Mat3::Zero();
  for (int k = table.begin(p); k < table.end(p); ++k) h += nodal[table.nodes[k]] * table.hessian[k];
  return h;
}

double laplacian(const ShapeFunctionTable& table, int p, const std::vector<double>& nodal) {
  check(table, p, nodal, 2, "laplacian");
  double l = 0.0;
  for (int k = table.begin(p); k < table.end(p); ++k) l += nodal[table.nodes[k]] * table.hessian[k].trace();
  return l;
}

Vec3 interpolate(const ShapeFunctionTable& table, int p, const std::vector<Vec3>& nodal) {
  check(table, p, nodal, 0, "interpolate");
  Vec3 u = Vec3::Zero();
  for (int k = table.begin(p); k < table.end(p); ++k) u += table.value[k] * nodal[table.nodes[k]];
  return u;
}

Mat3 gradient(const ShapeFunctionTable& table, int p, const std::vector<Vec3>& nodal) {
  check(table, p, nodal, 1, "gradient");
  Mat3 l = Mat3::Zero();
  for (int k = table.begin(p); k < table.end(p); ++k) l += nodal[table.nodes[k]] * table.gradient[k].transpose();
  return l;
}

double divergence(const ShapeFunctionTable& table, int p, const std::vector<Vec3>& nodal) {
  check(table, p, nodal, 1, "divergence");
  double d = 0.0;
  for (int k = table.begin(p); k < table.end(p); ++k) d += nodal[table.nodes[k]].dot(table.gradient[k]);
  return d;
}

Vec3 laplacian(const ShapeFunctionTable& table, int p, const std::vector<Vec3>& nodal) {
  check(table, p, nodal, 2, "laplacian");
  Vec3 l = Vec3::Zero();
  for (int k = table.begin(p); k < table.end(p); ++k) l += table.hessian[k].trace() * nodal[table.nodes[k]];
  return l;
}

bool reproduces_constants(const ShapeFunctionTable& table, int p, double tolerance) {
  double sum = 0;
  for (int k = table.begin(p); k < table.end(p); ++k) {
    if (!std::isfinite(table.value[k])) return false;
    sum += table.value[k];
  }
  return std::abs(sum - 1) <= tolerance;
}

}  // namespace ispg
