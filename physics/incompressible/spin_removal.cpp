#include "physics/incompressible/spin_removal.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "framework/run/simulation.hpp"
#include "framework/run/drop_volume.hpp"

namespace ispg {

namespace {

Vec3 sum(const Simulation& sim, const Vec3& v) {
  return Vec3(sim.comm().sum(v.x()), sim.comm().sum(v.y()), sim.comm().sum(v.z()));
}

// About the centre of mass c: L = sum m (x - c) x v and, if asked for, the inertia tensor
// I = sum m (|x - c|^2 1 - (x - c)(x - c)^T); one pass for both, for the metric and the removal.
struct RotationSums {
  Vec3 centre = Vec3::Zero();
  Vec3 angular_momentum = Vec3::Zero();
  Mat3 inertia = Mat3::Zero();
};

RotationSums rotation_about_centre(const Simulation& sim, bool with_inertia) {
  const auto& ps = sim.particles();
  const double rho = sim.material().density;
  RotationSums out;
  // The liquid has one density, so its centre of mass is the particles' volume-weighted
  // centroid, the drops' own (drop_volume.hpp).
  out.centre = drop_volume(sim).centroid;
  for (int p = 0; p < ps.num_owned(); ++p) {
    const Vec3 r = ps.position()[p] - out.centre;
    const double m = rho * ps.volume()[p];
    out.angular_momentum += m * r.cross(ps.velocity()[p]);
    if (with_inertia) out.inertia += m * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
  }
  out.angular_momentum = sum(sim, out.angular_momentum);
  if (with_inertia)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) out.inertia(i, j) = sim.comm().sum(out.inertia(i, j));
  return out;
}

}  // namespace

Vec3 angular_momentum(const Simulation& sim) { return rotation_about_centre(sim, false).angular_momentum; }

double remove_spin(Simulation& sim, const Mat3& axes, const Vec3& target) {
  auto& ps = sim.particles();
  const RotationSums now = rotation_about_centre(sim, true);
  const Vec3& c = now.centre;
  const Vec3& L = now.angular_momentum;
  const Mat3& inertia = now.inertia;
  // omega = (A I A)^+ A (L - L0): the pseudo-inverse on the free axes only (A is 0, a rank-1
  // projector or the identity).
  const Mat3 restricted = axes * inertia * axes;
  const Eigen::SelfAdjointEigenSolver<Mat3> eigen(restricted);
  const double scale = eigen.eigenvalues().cwiseAbs().maxCoeff();
  Mat3 pseudo_inverse = Mat3::Zero();
  for (int i = 0; i < 3; ++i)
    if (eigen.eigenvalues()[i] > 1e-12 * scale)
      pseudo_inverse += eigen.eigenvectors().col(i) * eigen.eigenvectors().col(i).transpose() / eigen.eigenvalues()[i];
  const Vec3 omega = pseudo_inverse * (axes * (L - target));
  for (int p = 0; p < ps.num_owned(); ++p) {
    const Vec3 spin = omega.cross(ps.position()[p] - c);
    ps.velocity()[p] -= spin;
    ps.smoothed_velocity()[p] -= spin;
  }
  return omega.norm();
}

}  // namespace ispg
