#include "physics/incompressible/spin_removal.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "framework/run/simulation.hpp"

namespace ispg {

namespace {

Vec3 sum(const Simulation& sim, const Vec3& v) {
  return Vec3(sim.comm().sum(v.x()), sim.comm().sum(v.y()), sim.comm().sum(v.z()));
}

// The liquid has one density, so its centre of mass is the particles' volume-weighted centroid.
Vec3 centre_of_mass(const Simulation& sim) {
  const auto& ps = sim.particles();
  double volume = 0;
  Vec3 first = Vec3::Zero();
  for (int p = 0; p < ps.num_owned(); ++p) {
    volume += ps.volume()[p];
    first += ps.volume()[p] * ps.position()[p];
  }
  volume = sim.comm().sum(volume);
  return volume > 0 ? Vec3(sum(sim, first) / volume) : Vec3(Vec3::Zero());
}

}  // namespace

Vec3 angular_momentum(const Simulation& sim) {
  const auto& ps = sim.particles();
  const Vec3 c = centre_of_mass(sim);
  Vec3 L = Vec3::Zero();
  for (int p = 0; p < ps.num_owned(); ++p)
    L += sim.material().density * ps.volume()[p] * (ps.position()[p] - c).cross(ps.velocity()[p]);
  return sum(sim, L);
}

double remove_spin(Simulation& sim, const Mat3& axes, const Vec3& target) {
  auto& ps = sim.particles();
  const Vec3 c = centre_of_mass(sim);
  const double rho = sim.material().density;
  Vec3 L = Vec3::Zero();
  Mat3 inertia = Mat3::Zero();
  for (int p = 0; p < ps.num_owned(); ++p) {
    const Vec3 r = ps.position()[p] - c;
    const double m = rho * ps.volume()[p];
    L += m * r.cross(ps.velocity()[p]);
    inertia += m * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
  }
  L = sum(sim, L);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) inertia(i, j) = sim.comm().sum(inertia(i, j));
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
