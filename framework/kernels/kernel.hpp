#pragma once
// Kernel (weight) functions of the meshfree approximation.
//
// A kernel is attached to a node J: its weight at a point x is w(x - x_J, a_J), where a_J
// is the node's support radius per axis, a = (DX, DY, DZ) * particle spacing (the
// dilation parameters of *SECTION_FPD; the paper recommends 1.4-1.8). The kernel is
// non-zero only where |r_i| < a_i for every axis (box, tensor-product support, LS-DYNA's
// default) or where |r ./ a| < 1 (spherical, ellipsoidal when the a_i differ).
//
// Normalisation constants cancel in moving least squares; each kernel nevertheless
// integrates to one over its support so that it can be used for plain smoothing too.
#include <string>

#include "framework/core/types.hpp"

namespace ispg {

/// Value and analytic derivatives of a kernel with respect to r (= with respect to the
/// evaluation point x, since r = x - x_J). Entries above the requested order are zero.
struct KernelDerivatives {
  double value = 0.0;
  Vec3 gradient = Vec3::Zero();
  Mat3 hessian = Mat3::Zero();
};

class Kernel {
 public:
  virtual ~Kernel();
  /// The name make_kernel() knows this kernel by.
  virtual std::string name() const = 0;
  /// True for tensor-product (box) support, false for spherical support.
  virtual bool box_support() const = 0;
  /// Smoothness class: the kernel has continuous derivatives up to this order.
  virtual int continuity() const = 0;
  /// Kernel value at r = x - x_J for support radii a (all components > 0).
  virtual double value(const Vec3& r, const Vec3& a) const = 0;
  /// Value and derivatives up to `order` (0, 1 or 2); throws ispg::Error otherwise.
  virtual KernelDerivatives evaluate(const Vec3& r, const Vec3& a, int order) const = 0;

  /// True when r lies strictly inside the support (where the kernel is positive).
  bool in_support(const Vec3& r, const Vec3& a) const;
};

/// Checks 0 <= order <= 2; `who` names the caller in the message.
void check_derivative_order(int order, const std::string& who);

}  // namespace ispg
