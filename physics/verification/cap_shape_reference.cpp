#include "physics/verification/cap_shape_reference.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

#include "framework/core/constants.hpp"
#include "framework/core/error.hpp"
#include "framework/kernels/kernel.hpp"
#include "framework/kernels/kernel_factory.hpp"
#include "framework/params/declare.hpp"
#include "framework/run/simulation.hpp"
#include "physics/verification/drop_volume.hpp"
#include "physics/verification/level_set_rays.hpp"
#include "physics/walls/walls_module.hpp"

namespace ispg {

SphericalCap spherical_cap(double volume, double theta) {
  const double c = std::cos(theta);
  const double R = std::cbrt(3 * volume / (kPi * (2 - 3 * c + c * c * c)));
  return {R, R * (1 - c), R * std::sin(theta), theta <= 0.5 * kPi ? 2 * R * std::sin(theta) : 2 * R};
}

Teuchos::ParameterList CapShapeReference::valid_parameters() {
  using namespace params;
  Teuchos::ParameterList v;
  add_text(v, "wall", "pad", "The wall (of the module walls) the drop sits on; a plane");
  add_real(v, "colour_support", 4.0, "spacing",
           "Support of the colour function whose level set is the measured surface (as sphere_shape_reference)", 1.0,
           16.0);
  add_integer(v, "directions", 400, "Rays over the upper half space along which the surface is found", 20, 100000);
  SampledMetrics::declare(v);
  return v;
}

CapShapeReference::CapShapeReference(const Teuchos::ParameterList& p, Simulation&)
    : wall_name_(p.get<std::string>("wall")),
      colour_support_(p.get<double>("colour_support")),
      directions_(p.get<int>("directions")),
      sampled_(p),
      kernel_(make_kernel("wendland_c2")) {}

CapShapeReference::~CapShapeReference() = default;

void CapShapeReference::initialise(Simulation& sim) {
  if (sim.comm().size() > 1)
    throw InputError("module cap_shape_reference runs on one MPI rank only (" + std::to_string(sim.comm().size()) +
                     " ranks requested): its colour function needs every particle near each surface point");
  const auto* walls = dynamic_cast<const WallsModule*>(sim.find_module("walls"));
  const std::size_t w = walls ? walls->walls().find(wall_name_) : WallSet::npos;
  if (w == WallSet::npos)
    throw InputError("module cap_shape_reference: no wall named '" + wall_name_ + "' in modules.walls.surfaces");
  wall_ = &walls->walls().wall(w);
  contact_angle_ = walls->walls().properties(w).contact_angle_deg * kPi / 180.0;
}

namespace {

/// Centre and radius of the sphere through points in the least-squares sense of
/// |x|^2 = 2 c . x + (R^2 - |c|^2), linear in c and the bracket.
std::pair<Vec3, double> fit_sphere(const std::vector<Vec3>& x) {
  Eigen::MatrixXd A(x.size(), 4);
  Eigen::VectorXd b(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    A.row(i) << 2 * x[i].x(), 2 * x[i].y(), 2 * x[i].z(), 1.0;
    b(i) = x[i].squaredNorm();
  }
  const Eigen::Vector4d s = A.colPivHouseholderQr().solve(b);
  const Vec3 c = s.head<3>();
  return {c, std::sqrt(std::max(0.0, s(3) + c.squaredNorm()))};
}

}  // namespace

void CapShapeReference::add_metrics(const Simulation& sim, Metrics& m) const {
  // Measured every step, the shape cost 17% of tutorial 01's run.
  sampled_.add(sim.step(), m, [&](Metrics& now) { measure(sim, now); });
}

void CapShapeReference::measure(const Simulation& sim, Metrics& m) const {
  const auto& ps = sim.particles();
  const int n = ps.num_owned();
  if (n == 0 || wall_ == nullptr) return;
  const DropVolume drop = drop_volume(sim);
  double h = 0;
  for (int p = 0; p < n; ++p) h = std::max(h, ps.spacing()[p]);
  const double a = colour_support_ * h;
  // The pad: its plane under the centroid; n_w points into the liquid.
  const WallPointQuery pad = wall_->query(drop.centroid);
  const Vec3 up = pad.normal;
  // The liquid and its mirror images across the pad (those within the support).
  std::vector<Vec3> x(ps.position().begin(), ps.position().begin() + n);
  std::vector<double> v(ps.volume().begin(), ps.volume().begin() + n);
  for (int p = 0; p < n; ++p) {
    const double d = (ps.position()[p] - pad.closest_point).dot(up);
    if (d < a) {
      x.push_back(ps.position()[p] - 2 * d * up);
      v.push_back(ps.volume()[p]);
    }
  }
  const BatchedColour colour = particle_colour(x.data(), v.data(), static_cast<int>(x.size()), *kernel_, a);
  const SphericalCap cap = spherical_cap(drop.volume, contact_angle_);
  if (!rays_) {
    // The upper half of a Fibonacci sphere twice as dense, the wall normal first.
    std::vector<Vec3> d{up};
    for (const Vec3& e : fibonacci_directions(2 * directions_))
      if (e.dot(up) > 0) d.push_back(e);
    rays_ = std::make_unique<LevelSetRays>(d, 0.5 * h, 4 * std::max(cap.radius, cap.width) + a);
  }
  const double centroid_height = (drop.centroid - pad.closest_point).dot(up);
  const Vec3 origin = drop.centroid - 0.5 * centroid_height * up;
  const std::vector<double> r = rays_->crossings(colour, origin, 1e-10 * cap.radius);
  std::vector<Vec3> surface(r.size());
  double height = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    surface[i] = origin + r[i] * rays_->directions()[i] - pad.closest_point;  // relative to the pad point
    height = std::max(height, surface[i].dot(up));
  }
  // The sphere, away from the contact circle (its centre on the pad's normal through the
  // fitted centre, its radius on the pad sqrt(R^2 - z_c^2)).
  std::pair<Vec3, double> sphere = fit_sphere(surface);
  std::vector<Vec3> kept;
  for (int pass = 0; pass < 3; ++pass) {
    const Vec3 c = sphere.first;
    const double zc = c.dot(up);
    const double rb = std::sqrt(std::max(0.0, sphere.second * sphere.second - zc * zc));
    kept.clear();
    for (const Vec3& s : surface) {
      const Vec3 rel = s - c;
      const double z = s.dot(up);
      const double radial = (rel - rel.dot(up) * up).norm();
      if (std::hypot(radial - rb, z) > a) kept.push_back(s);
    }
    if (kept.size() < 10) break;  // keep the previous fit
    sphere = fit_sphere(kept);
  }
  const Vec3 c = sphere.first;
  const double R = sphere.second;
  const double zc = c.dot(up);
  const double base_radius = std::sqrt(std::max(0.0, R * R - zc * zc));
  double rms = 0, extent = 0;
  for (const Vec3& s : kept) rms += std::pow((s - c).norm() - R, 2);
  rms = kept.empty() ? 0.0 : std::sqrt(rms / kept.size()) / R;
  for (const Vec3& s : surface) {
    const Vec3 rel = s - c;
    extent = std::max(extent, (rel - rel.dot(up) * up).norm());
  }
  const double theta = 2 * std::atan2(height, base_radius);
  const double width = theta <= 0.5 * kPi ? 2 * base_radius : 2 * extent;
  m.set("cap_height", height, "length", "top of the free surface (colour level set) above the wall");
  m.set("cap_width", width, "length", "base diameter up to 90 degrees, largest width above (header)");
  m.set("cap_base_radius", base_radius, "length", "radius of the fitted sphere's circle on the wall");
  m.set("cap_contact_angle", theta * 180 / kPi, "degree", "contact angle of the shape, tan(theta/2) = h / r_b");
  m.set("cap_height_error", height / cap.height - 1, "", "relative error of the height against the spherical cap");
  m.set("cap_width_error", width / cap.width - 1, "", "relative error of the width against the spherical cap");
  m.set("cap_sphere_rms", rms, "", "rms distance of the level set from the fitted sphere, over its radius");

  // The volume the level set encloses above the pad, sum r^3/3 over equal solid angles,
  // each ray cut at the pad: the particles' volumes are constant, the space they fill is
  // not, and the shape's height and width follow the latter.
  if (!volume_rays_)
    volume_rays_ = std::make_unique<LevelSetRays>(fibonacci_directions(2 * directions_), 0.5 * h,
                                                  4 * std::max(cap.radius, cap.width) + a);
  const std::vector<double> rv = volume_rays_->crossings(colour, origin, 1e-10 * cap.radius);
  double enclosed = 0;
  for (std::size_t i = 0; i < rv.size(); ++i) {
    const double down = -volume_rays_->directions()[i].dot(up);
    const double to_pad = down > 0 ? 0.5 * centroid_height / down : rv[i];
    enclosed += std::pow(std::min(rv[i], to_pad), 3) / 3;
  }
  enclosed *= 4 * kPi / static_cast<double>(rv.size());
  m.set("cap_level_set_volume", enclosed, "length^3", "volume inside the colour level set above the wall");
  m.set("cap_level_set_volume_error", enclosed / drop.volume - 1, "",
        "that volume against the particles' (the spherical cap's) volume");
}

}  // namespace ispg
