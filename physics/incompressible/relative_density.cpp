#include "physics/incompressible/relative_density.hpp"

#include <cmath>

#include "framework/kernels/wendland_c2_kernel.hpp"
#include "framework/particles/particle_set.hpp"
#include "geometry/walls/wall_set.hpp"
#include "physics/incompressible/free_surface_detection.hpp"

namespace ispg {

namespace {
// The Wendland C2 kernel of unit radius, normalised to one over the unit ball (the
// framework's profile; the free-surface detection's filled fraction uses the same).
double wendland(double q) { return WendlandC2Profile::value(q) / WendlandC2Profile::kBallIntegral; }
}  // namespace

double lattice_number_density(double support_factor) {
  const int n = static_cast<int>(std::ceil(support_factor));
  double sum = 0.0;
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j)
      for (int k = -n; k <= n; ++k)
        sum += wendland(std::sqrt(double(i * i + j * j + k * k)) / support_factor);
  return sum / (support_factor * support_factor * support_factor);
}

std::vector<double> relative_density(const ParticleSet& ps, const NeighbourList& neighbours, const WallSet* walls,
                                     double support_factor) {
  const int n = ps.num_owned();
  const double lattice = lattice_number_density(support_factor);
  const auto& x = ps.position();
  const auto& V = ps.volume();
  const auto& h = ps.spacing();
  std::vector<double> rho(n, 0.0);
  for (int p = 0; p < n; ++p) {
    const double radius = support_factor * h[p];
    double sum = 0.0;
    for (int k = neighbours.begin(p); k < neighbours.end(p); ++k) {  // the particle itself included
      const LocalIndex J = neighbours.neighbours[k];
      sum += V[J] * wendland((x[J] - x[p]).norm() / radius);
    }
    sum /= radius * radius * radius;
    if (walls)
      for (std::size_t w = 0; w < walls->size(); ++w)
        sum += filled_fraction_beyond_plane(walls->wall(w).signed_distance(x[p]) / radius) * V[p] /
               (h[p] * h[p] * h[p]);
    rho[p] = sum / lattice * h[p] * h[p] * h[p] / V[p];
  }
  return rho;
}

}  // namespace ispg
