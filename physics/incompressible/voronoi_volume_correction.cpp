#include "physics/incompressible/voronoi_volume_correction.hpp"

#include <algorithm>
#include <cmath>

#include "framework/core/error.hpp"
#include "framework/discretization/discretization.hpp"
#include "framework/run/simulation.hpp"
#include "geometry/cells/voronoi_cell_volumes.hpp"

namespace ispg {

VoronoiVolumeCorrection::VoronoiVolumeCorrection(ParticleSet& particles, int sweeps, double step)
    : sweeps_(sweeps), step_(step) {
  if (sweeps < 1) throw InputError("the Voronoi volume correction needs at least one sweep");
  if (!(step > 0 && step <= 1)) throw InputError("the Voronoi volume correction's step must be in (0, 1]");
  change_ = particles.add_vector({"voronoi_correction", FieldType::Vector, "length",
                                  "scratch: the Voronoi volume correction's move and change", false, false});
}

VoronoiCorrectionReport VoronoiVolumeCorrection::apply(Simulation& sim, const std::vector<char>& held,
                                                       double max_extent, const AddImages& add_images,
                                                       const Restrict& restrict_change, std::vector<Vec3>& move) const {
  auto& ps = sim.particles();
  auto& disc = sim.discretization();
  const int n = ps.num_owned();
  const int local = ps.num_local();
  auto& change = ps.vector(change_);
  if (static_cast<int>(held.size()) != local)
    throw Error("VoronoiVolumeCorrection::apply: held must cover the owned particles and the ghosts");

  VoronoiCorrectionReport report;
  std::vector<Vec3> x;
  std::vector<char> fixed;
  std::vector<std::vector<VoronoiFacet>> facets;
  for (int sweep = 0; sweep < sweeps_; ++sweep) {
    // Where the particles go with the moves so far, ghosts included, and the images the
    // caller adds (mirror images across walls), which move with their sources: they are not
    // moved by the sweep, and the facet between a particle and its own image (the wall face)
    // does not move with the particle.
    std::copy(move.begin(), move.end(), change.begin());
    disc.update_ghosts(ps, {change_.index});
    x.resize(local);
    for (int p = 0; p < local; ++p) x[p] = ps.position()[p] + change[p];
    if (add_images) add_images(x, max_extent);
    fixed.assign(x.size(), 1);
    std::copy(held.begin(), held.end(), fixed.begin());
    const std::vector<double> cell = voronoi_cell_volumes(x, n, max_extent, &facets);

    std::fill(change.begin(), change.end(), Vec3::Zero());
    long long constraints = 0;
    double worst = 0;
    for (int i = 0; i < n; ++i) {
      if (fixed[i] || !(cell[i] > 0)) continue;
      const double violation = cell[i] - ps.volume()[i];
      worst = std::max(worst, std::abs(violation) / ps.volume()[i]);
      ++constraints;
      // The derivatives of |cell_i| (voronoi_cell_volumes.hpp: VoronoiFacet): by x_i, and by
      // each particle across a facet. The held ones count in the norm as if they moved, which
      // shortens the step next to them (the setting measured in the header).
      Vec3 own = Vec3::Zero();
      double norm2 = 0;
      for (const VoronoiFacet& f : facets[i]) {
        if (f.across >= local) continue;  // an image: the wall face, fixed
        const double d = (x[f.across] - x[i]).norm();
        own += f.area / d * (f.centroid - x[i]);
        norm2 += (f.area / d * (x[f.across] - f.centroid)).squaredNorm();
      }
      norm2 += own.squaredNorm();
      if (!(norm2 > 0)) continue;
      const double lambda = -violation / norm2;
      change[i] += lambda * own;
      for (const VoronoiFacet& f : facets[i]) {
        if (fixed[f.across]) continue;
        const double d = (x[f.across] - x[i]).norm();
        change[f.across] += lambda * f.area / d * (x[f.across] - f.centroid);
      }
    }
    disc.reverse_add(ps, {change_.index});
    if (sweep == 0) {
      report.constraints = sim.comm().sum(constraints);
      report.worst_before = sim.comm().max(worst);
    }
    report.worst_after = sim.comm().max(worst);
    for (int p = 0; p < n; ++p)
      if (!fixed[p]) move[p] += step_ * (restrict_change ? restrict_change(p, change[p]) : change[p]);
  }
  return report;
}

}  // namespace ispg
