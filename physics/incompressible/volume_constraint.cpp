#include "physics/incompressible/volume_constraint.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "framework/parallel/communicator.hpp"
#include "geometry/surface/closed_surface_mesh.hpp"

namespace ispg {

VolumeConstraintReport constrain_surface_volume(const Communicator& comm, const std::vector<Vec3>& position,
                                                double alpha_radius, double target, double relaxation,
                                                std::vector<Vec3>& move) {
  const int n = static_cast<int>(move.size());
  // Every rank's particles, in rank order: x and d per particle.
  const std::vector<long long> counts = comm.all_gather(static_cast<long long>(n));
  const long long total = std::accumulate(counts.begin(), counts.end(), 0LL);
  const long long first = std::accumulate(counts.begin(), counts.begin() + comm.rank(), 0LL);
  std::vector<double> packed(static_cast<std::size_t>(6 * total), 0.0);
  for (int p = 0; p < n; ++p) {
    double* slot = &packed[static_cast<std::size_t>(6 * (first + p))];
    for (int c = 0; c < 3; ++c) {
      slot[c] = position[p][c];
      slot[3 + c] = move[p][c];
    }
  }
  comm.sum_in_place(packed);
  std::vector<Vec3> x(total), d(total);
  for (long long i = 0; i < total; ++i)
    for (int c = 0; c < 3; ++c) {
      x[i][c] = packed[6 * i + c];
      d[i][c] = packed[6 * i + 3 + c];
    }

  VolumeConstraintReport report;
  // Every rank builds the same surface from the same data, so all agree on delta.
  const ClosedSurfaceMesh mesh = body_surface(x, alpha_radius);
  report.surface_points = std::count(mesh.on_surface.begin(), mesh.on_surface.end(), 1);
  if (mesh.triangles.empty()) return report;
  report.volume = enclosed_volume(mesh, x);
  const double goal = target > 0 ? report.volume + relaxation * (target - report.volume) : report.volume;
  std::vector<Vec3> moved(total);
  double delta = 0;
  for (int newton = 0; newton < 3; ++newton) {
    for (long long i = 0; i < total; ++i) moved[i] = x[i] + d[i] + delta * mesh.normal[i];
    const double rate = volume_rate(mesh, moved, mesh.normal);
    if (!(std::abs(rate) > 0)) return report;
    delta += (goal - enclosed_volume(mesh, moved)) / rate;
  }
  if (!std::isfinite(delta)) return report;
  report.applied = true;
  report.offset = delta;
  for (int p = 0; p < n; ++p) move[p] += delta * mesh.normal[first + p];
  return report;
}

}  // namespace ispg
