#include "geometry/surface/contact_line_angle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "framework/core/constants.hpp"

namespace ispg {

namespace {
// The header's reading at one contact-line point, before the average along the line.
double angle_at(const std::vector<Vec3>& x, const std::vector<Vec3>& outward, const ContactLinePoint& c,
                const ContactLineAngleSettings& s) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double h = s.spacing;
  const Vec3& n_w = c.wall_normal;
  const Vec3& xp = x[c.point];
  Vec3 t = outward[c.point] - outward[c.point].dot(n_w) * n_w;
  if (t.norm() < 0.3) return nan;  // a surface facing away from the wall: no contact line here
  t.normalize();
  const Vec3 e = n_w.cross(t);
  const double k_m = 0.5 * c.mean_curvature;
  const double width = s.line_width * h;
  double sum = 0, weights = 0;
  for (std::size_t q = 0; q < x.size(); ++q) {
    const Vec3 D = x[q] - xp;
    const double a = D.dot(n_w);
    const double along = D.dot(e);
    if (a <= s.min_height * h || a >= s.max_height * h || std::abs(along) >= width) continue;
    if (outward[q].dot(t) <= 0) continue;
    const double u = along / width;
    const double w = (1 - u * u) * (1 - u * u);
    sum += w * (std::atan2(a, D.dot(t)) - 0.5 * k_m * D.norm());
    weights += w;
  }
  if (weights == 0) return nan;
  const double phi_p = sum / weights;  // the meridian's tangent at p's height
  const double theta_p = kPi - phi_p;
  const double arc = (c.wall_distance + 0.5 * h * std::cos(theta_p)) / std::max(std::sin(theta_p), 0.2);
  return kPi - (phi_p - k_m * arc);
}
}  // namespace

std::vector<double> contact_line_angles(const std::vector<Vec3>& x, const std::vector<Vec3>& outward,
                                        const std::vector<ContactLinePoint>& line,
                                        const ContactLineAngleSettings& s) {
  std::vector<double> single(line.size());
  for (std::size_t i = 0; i < line.size(); ++i) single[i] = angle_at(x, outward, line[i], s);
  const double width = s.line_width * s.spacing;
  std::vector<double> out(line.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 0; i < line.size(); ++i) {
    double sum = 0;
    int count = 0;
    for (std::size_t j = 0; j < line.size(); ++j)
      if (std::isfinite(single[j]) && (x[line[j].point] - x[line[i].point]).norm() < width) {
        sum += single[j];
        ++count;
      }
    if (count > 0) out[i] = sum / count;
  }
  return out;
}

}  // namespace ispg
