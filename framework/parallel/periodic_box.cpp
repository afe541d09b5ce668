#include "framework/parallel/periodic_box.hpp"

#include <cmath>
#include <sstream>

#include "framework/core/error.hpp"
#include "framework/particles/particle_set.hpp"

namespace ispg {

PeriodicBox::PeriodicBox(const Vec3& lower, const Vec3& upper, const std::array<bool, 3>& periodic)
    : lower_(lower), upper_(upper), periodic_(periodic) {
  for (int d = 0; d < 3; ++d) {
    if (!periodic_[d]) continue;
    const double length = upper[d] - lower[d];
    if (!(length > 0.0) || !std::isfinite(length) || !std::isfinite(lower[d]))
      throw Error("PeriodicBox: axis " + std::to_string(d) + " is periodic but its bounds [" +
                  std::to_string(lower[d]) + ", " + std::to_string(upper[d]) +
                  ") do not give a finite positive period; need lower < upper");
  }
}

Vec3 PeriodicBox::wrap(const Vec3& x) const {
  Vec3 y = x;
  for (int d = 0; d < 3; ++d) {
    if (!periodic_[d]) continue;
    const double length = upper_[d] - lower_[d];
    double t = x[d] - lower_[d];
    t -= length * std::floor(t / length);
    // Rounding can leave t = length (for t slightly below 0) or a hair below 0.
    if (t >= length || t < 0.0) t = 0.0;
    y[d] = lower_[d] + t;
    if (y[d] >= upper_[d]) y[d] = lower_[d];
  }
  return y;
}

void PeriodicBox::wrap_owned(ParticleSet& ps) const {
  if (!any_periodic()) return;
  auto& x = ps.position();
  for (int i = 0; i < ps.num_owned(); ++i) {
    if (!x[i].allFinite()) {
      std::ostringstream s;
      s << "PeriodicBox::wrap_owned: owned particle " << i << " (global id " << ps.global_id()[i]
        << ") has a non-finite position (" << x[i].x() << ", " << x[i].y() << ", " << x[i].z() << ")";
      throw Error(s.str());
    }
    x[i] = wrap(x[i]);
  }
}

bool PeriodicBox::inside(const Vec3& x) const {
  for (int d = 0; d < 3; ++d)
    if (periodic_[d] && !(x[d] >= lower_[d] && x[d] < upper_[d])) return false;
  return true;
}

Vec3 PeriodicBox::minimum_image(const Vec3& r) const {
  Vec3 m = r;
  for (int d = 0; d < 3; ++d) {
    if (!periodic_[d]) continue;
    const double length = upper_[d] - lower_[d];
    m[d] = r[d] - length * std::round(r[d] / length);
  }
  return m;
}

std::vector<Vec3> PeriodicBox::image_shifts() const {
  std::vector<Vec3> shifts{Vec3::Zero()};
  for (int d = 0; d < 3; ++d) {
    if (!periodic_[d]) continue;
    const std::size_t n = shifts.size();
    for (int sign : {-1, 1})
      for (std::size_t k = 0; k < n; ++k) {
        Vec3 s = shifts[k];
        s[d] = sign * length(d);
        shifts.push_back(s);
      }
  }
  return shifts;
}

}  // namespace ispg
