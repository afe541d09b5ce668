#include "physics/verification/sphere_shape_reference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "framework/core/constants.hpp"
#include "framework/core/error.hpp"
#include "framework/kernels/kernel.hpp"
#include "framework/kernels/kernel_factory.hpp"
#include "framework/neighbours/cell_list.hpp"
#include "framework/neighbours/neighbour_search.hpp"
#include "framework/params/declare.hpp"
#include "framework/run/simulation.hpp"
#include "physics/verification/drop_volume.hpp"

namespace ispg {

Teuchos::ParameterList SphereShapeReference::valid_parameters() {
  using namespace params;
  Teuchos::ParameterList v;
  add_real(v, "colour_support", 4.0, "spacing",
           "Support of the colour function whose level set C = 1/2 is the measured surface (the header says why 4)",
           1.0, 16.0);
  add_integer(v, "directions", 200, "Directions from the centroid along which the surface radius is found", 6,
              100000);
  return v;
}

SphereShapeReference::SphereShapeReference(const Teuchos::ParameterList& p, Simulation&)
    : colour_support_(p.get<double>("colour_support")),
      directions_(p.get<int>("directions")),
      kernel_(make_kernel("wendland_c2")) {
  // Fibonacci-sphere directions: nearly uniform, none repeated.
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  direction_.resize(directions_);
  for (int i = 0; i < directions_; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / directions_;
    const double s = std::sqrt(std::max(0.0, 1.0 - z * z));
    direction_[i] = Vec3(s * std::cos(golden * i), s * std::sin(golden * i), z);
  }
}

SphereShapeReference::~SphereShapeReference() = default;

void SphereShapeReference::initialise(Simulation& sim) {
  if (sim.comm().size() > 1)
    throw InputError("module sphere_shape_reference runs on one MPI rank only (" + std::to_string(sim.comm().size()) +
                     " ranks requested): its colour function needs every particle near each surface point");
}

void SphereShapeReference::add_metrics(const Simulation& sim, Metrics& m) const {
  const auto& ps = sim.particles();
  const int n = ps.num_owned();
  if (n == 0) return;
  const DropVolume drop = drop_volume(sim);
  const double R = drop.radius;
  double h = 0;
  for (int p = 0; p < n; ++p) h = std::max(h, ps.spacing()[p]);
  const double a = colour_support_ * h;
  const CellList cells(ps.position().data(), n, Vec3::Constant(a));

  const std::vector<Vec3>& d = direction_;
  std::vector<Vec3> points(directions_);
  auto colour = [&](const std::vector<double>& r) {
    for (int i = 0; i < directions_; ++i) points[i] = drop.centroid + r[i] * d[i];
    const NeighbourList near = find_neighbours(cells, points.data(), directions_, SearchSupport::sphere(a));
    std::vector<double> c(directions_, 0.0);
    for (int i = 0; i < directions_; ++i)
      for (int k = near.begin(i); k < near.end(i); ++k) {
        const int J = near.neighbours[k];
        c[i] += ps.volume()[J] * kernel_->value(points[i] - ps.position()[J], Vec3::Constant(a));
      }
    return c;
  };
  // The bracket of each crossing: half a spacing either side of the last step's radius
  // when that still brackets it everywhere (the surface moves far less than that in a
  // step), else a march out from the centroid in half spacings to the first point outside.
  std::vector<double> inside(directions_, 0.0), outside(directions_, -1.0), r(directions_, 0.0);
  const double step = 0.5 * h;
  // The colour at both ends of each bracket, which the root finder starts from.
  std::vector<double> c_in, c_out;
  bool bracketed = static_cast<int>(last_radius_.size()) == directions_;
  if (bracketed) {
    for (int i = 0; i < directions_; ++i) {
      inside[i] = std::max(0.0, last_radius_[i] - step);
      outside[i] = last_radius_[i] + step;
    }
    c_in = colour(inside);
    c_out = colour(outside);
    for (int i = 0; i < directions_ && bracketed; ++i) bracketed = c_in[i] >= 0.5 && c_out[i] < 0.5;
  }
  if (!bracketed) {
    std::fill(inside.begin(), inside.end(), 0.0);
    std::fill(outside.begin(), outside.end(), -1.0);
    const double far = 3.0 * R + a;
    for (double s = step; s <= far; s += step) {
      bool all_found = true;
      std::fill(r.begin(), r.end(), s);
      const std::vector<double> c = colour(r);
      for (int i = 0; i < directions_; ++i) {
        if (outside[i] >= 0) continue;
        if (c[i] < 0.5) outside[i] = s;
        else inside[i] = s;
        all_found = all_found && outside[i] >= 0;
      }
      if (all_found) break;
    }
    for (int i = 0; i < directions_; ++i)
      if (outside[i] < 0) throw Error("sphere_shape_reference: no surface within 3 R of the centroid along a direction");
    c_in = colour(inside);
    c_out = colour(outside);
  }
  // Within the bracket C - 1/2 is smooth: false position with the Illinois modification
  // (the kept end's value halved when the same end stays twice) converges in a few
  // evaluations where bisection took thirty; each evaluation is a batched colour sum.
  std::vector<double> f_in(directions_), f_out(directions_), root(directions_);
  std::vector<int> kept(directions_, 0);  // +1: the inside end stayed last time, -1: the outside end
  std::vector<char> done(directions_, 0);
  for (int i = 0; i < directions_; ++i) {
    f_in[i] = c_in[i] - 0.5;
    f_out[i] = c_out[i] - 0.5;
  }
  const double tolerance = 1e-12 * R;
  for (int iteration = 0; iteration < 60; ++iteration) {
    bool all_done = true;
    for (int i = 0; i < directions_; ++i) {
      root[i] = (inside[i] * f_out[i] - outside[i] * f_in[i]) / (f_out[i] - f_in[i]);
      r[i] = root[i];
      all_done = all_done && done[i];
    }
    if (all_done) break;
    const std::vector<double> c = colour(r);
    for (int i = 0; i < directions_; ++i) {
      if (done[i]) continue;
      const double f = c[i] - 0.5;
      if (f < 0) {
        outside[i] = r[i];
        f_out[i] = f;
        if (kept[i] == 1) f_in[i] *= 0.5;
        kept[i] = 1;
      } else {
        inside[i] = r[i];
        f_in[i] = f;
        if (kept[i] == -1) f_out[i] *= 0.5;
        kept[i] = -1;
      }
      done[i] = outside[i] - inside[i] < tolerance || std::abs(f) < 1e-14;
    }
  }
  last_radius_ = root;
  double lo = std::numeric_limits<double>::infinity(), hi = 0, sum = 0;
  for (int i = 0; i < directions_; ++i) {
    const double radius = root[i];
    lo = std::min(lo, radius);
    hi = std::max(hi, radius);
    sum += radius;
  }
  m.set("surface_radius_spread", (hi - lo) / R, "",
        "(max - min) radius of the colour level set about the centroid, over R (sphere of the volume)");
  m.set("surface_radius_mean", sum / directions_ / R, "", "mean radius of the colour level set, over R");
}

}  // namespace ispg
