#include "physics/walls/walls_module.hpp"

#include <algorithm>
#include <limits>

#include "framework/core/error.hpp"
#include "framework/discretization/discretization.hpp"
#include "framework/params/declare.hpp"
#include "framework/run/simulation.hpp"
#include "geometry/walls/wall_parameters.hpp"

namespace ispg {

Teuchos::ParameterList WallsModule::valid_parameters() {
  using namespace params;
  Teuchos::ParameterList v;
  declare_wall_parameters(add_named_sections(v, "surfaces", "The walls, one user-named section each"));
  add_real(v, "contact_distance", 0.75, "spacing",
           "A particle nearer a wall than this many spacings is a wall particle (Neumann pressure row, "
           "velocity condition)",
           0.0, 2.0);
  add_real(v, "contact_entry_distance", 0.6, "spacing",
           "A particle that was not a wall particle becomes one only nearer than this (after the first "
           "classification, which uses contact_distance): a particle hanging at the threshold does not flip "
           "between interior and wall rows",
           0.0, 2.0);
  add_real(v, "min_distance", 0.0, "spacing",
           "After each move, particles are put back at least this many spacings from every wall", 0.0, 0.5);
  add_real(v, "layer_settling", 0.0, "",
           "After each move, a wall particle farther from its wall than layer_distance is moved this fraction of "
           "the excess towards it (walls_module.hpp: first layer); 0 = off", 0.0, 1.0);
  add_choice(v, "contact_line_velocity", "tangential", {"tangential", "outflow"},
             "Free slip at a wall particle on the free surface (a contact line): tangential = it keeps only its "
             "velocity along the walls (walls_module.cpp, free_slip_velocity, says why: a dam-break toe was ejected); outflow = it "
             "loses only a flow into the wall, as the other wall particles, so a receding contact line can lift off "
             "(walls_module.hpp: receding contact lines)");
  add_boolean(v, "layer_settling_surface", true,
              "layer_settling moves the wall particles on the free surface (the contact line's) too; false: only "
              "those under the surface settle, so that a receding contact line can lift off the wall "
              "(walls_module.hpp: receding contact lines)");
  add_real(v, "layer_gap_filling", 0.0, "",
           "After each move, a particle above a gap of the first layer (no wall particle within layer_gap_radius "
           "along the wall) is moved this fraction of its excess over layer_distance towards the wall "
           "(walls_module.hpp: gaps of the first layer); 0 = off", 0.0, 1.0);
  add_real(v, "layer_gap_radius", 0.75, "spacing",
           "layer_gap_filling: a gap is where no wall particle is nearer than this along the wall", 0.3, 1.5);
  add_real(v, "layer_distance", 0.5, "spacing",
           "Where layer_settling puts the first layer: 0.5 for cell-centred particles, whose volumes then reach "
           "the wall", 0.0, 1.0);
  return v;
}

WallsModule::WallsModule(const Teuchos::ParameterList& p, Simulation& sim)
    : walls_(make_wall_set(p.sublist("surfaces"))),
      contact_distance_(p.get<double>("contact_distance")),
      contact_entry_distance_(p.get<double>("contact_entry_distance")),
      min_distance_(p.get<double>("min_distance")),
      layer_settling_(p.get<double>("layer_settling")),
      layer_distance_(p.get<double>("layer_distance")),
      layer_gap_filling_(p.get<double>("layer_gap_filling")),
      layer_gap_radius_(p.get<double>("layer_gap_radius")),
      settle_surface_(p.get<bool>("layer_settling_surface")),
      contact_line_outflow_(p.get<std::string>("contact_line_velocity") == "outflow") {
  if (walls_.empty())
    throw InputError("module walls: no wall given; add a section under modules.walls.surfaces");
  auto& ps = sim.particles();
  wall_normal_ = ps.add_vector({"wall_normal", FieldType::Vector, "1",
                                "unit normal of the nearest wall, into the fluid (wall particles only)", true, false});
  // A wall particle whose neighbourhood is degenerate (the rim of a contact line) gets its
  // reduced basis in the wall's tangent plane (discretization.reduced_basis_fallback).
  sim.discretization().set_reduced_basis_normals(wall_normal_.index);
  wall_index_ = ps.add_integer(
      {"wall_index", FieldType::Integer, "", "index of the nearest wall (wall particles), else -1", false, false});
}

void WallsModule::classify(ParticleSet& ps) const {
  auto& flags = ps.flags();
  auto& normal = ps.vector(wall_normal_);
  auto& index = ps.integer(wall_index_);
  for (int p = 0; p < ps.num_local(); ++p) {
    const NearestWall near = walls_.nearest(ps.position()[p]);
    // Hysteresis: a particle that was not a wall particle at the last classification
    // becomes one only nearer than contact_entry_distance. Measured on a drop spreading on
    // a pad (11 per edge): a particle that filled a gap of the first layer from above hung
    // at 0.75 spacings, its row flipped between interior and wall, and from the flip on the
    // wall rows around it swung to p = -52 against 2.7 and the run blew up.
    const bool was = classified_ && (flags[p] & kWallContact);
    const double reach = (was || !classified_) ? contact_distance_ : std::min(contact_entry_distance_, contact_distance_);
    if (near.signed_distance < reach * ps.spacing()[p]) {
      flags[p] |= kWallContact;
      normal[p] = walls_.wall(near.index).normal(ps.position()[p]);
      index[p] = static_cast<std::int64_t>(near.index);
    } else {
      flags[p] &= ~std::int64_t(kWallContact);
      normal[p] = Vec3::Zero();
      index[p] = -1;
    }
  }
  classified_ = true;
}

int WallsModule::keep_out(ParticleSet& ps, const std::vector<VectorFieldId>& velocities) const {
  if (layer_settling_ > 0 || layer_gap_filling_ > 0) {
    // The first layer (header): a wall particle above layer_distance is moved part of the
    // way down along its wall's normal (layer_settling), and so is a particle above a gap of
    // the layer (layer_gap_filling; mark_layer_gaps, which never marks a wall particle). The
    // flags are those of the classification before this move.
    const auto& flags = ps.flags();
    for (int p = 0; p < ps.num_owned(); ++p) {
      double fraction = 0;
      if (flags[p] & kWallContact) {
        if (settle_surface_ || !(flags[p] & kFreeSurface)) fraction = layer_settling_;
      } else if (flags[p] & kLayerGapAbove) {
        fraction = layer_gap_filling_;
      }
      if (!(fraction > 0)) continue;
      Vec3& x = ps.position()[p];
      const NearestWall near = walls_.nearest(x);
      const double excess = near.signed_distance - layer_distance_ * ps.spacing()[p];
      if (excess > 0) x -= fraction * excess * walls_.wall(near.index).normal(x);
    }
  }
  int moved = 0;
  for (int p = 0; p < ps.num_owned(); ++p) {
    Vec3& x = ps.position()[p];
    const Vec3 y = walls_.project_out(x, min_distance_ * ps.spacing()[p]);
    if (y == x) continue;
    ++moved;
    x = y;
    // The particle was stopped by the wall nearest its new place: it keeps no velocity into it.
    const NearestWall near = walls_.nearest(x);
    const Vec3 n = walls_.wall(near.index).normal(x);
    for (const auto& id : velocities) {
      Vec3& v = ps.vector(id)[p];
      const double vn = v.dot(n);
      if (vn < 0) v -= vn * n;
    }
  }
  last_pushed_ += moved;
  // The check that nothing crossed: the smallest signed distance of any particle to any
  // wall after the push-back, in spacings (>= min_distance - round-off when all is well).
  for (int p = 0; p < ps.num_owned(); ++p)
    min_distance_seen_ = std::min(min_distance_seen_, walls_.nearest(ps.position()[p]).signed_distance / ps.spacing()[p]);
  return moved;
}

void WallsModule::mark_layer_gaps(ParticleSet& ps, const NeighbourList& neighbours) const {
  auto& flags = ps.flags();
  for (int p = 0; p < ps.num_owned(); ++p) {
    flags[p] &= ~kLayerGapAbove;
    if (!(layer_gap_filling_ > 0) || (flags[p] & (kWallContact | kFreeSurface))) continue;
    const Vec3& x = ps.position()[p];
    const double h = ps.spacing()[p];
    const NearestWall near = walls_.nearest(x);
    if (near.signed_distance > 1.75 * h) continue;  // not the second layer
    const Vec3 n = walls_.wall(near.index).normal(x);
    const double radius = layer_gap_radius_ * h;
    bool covered = false;
    for (int k = neighbours.begin(p); k < neighbours.end(p) && !covered; ++k) {
      const LocalIndex J = neighbours.neighbours[k];
      if (!(flags[J] & kWallContact)) continue;
      const Vec3 r = ps.position()[J] - x;
      covered = (r - r.dot(n) * n).norm() < radius;  // the distance along the wall
    }
    if (!covered) flags[p] |= kLayerGapAbove;
  }
}

void WallsModule::near_faces(const Vec3& x, double reach, std::vector<Vec3>& faces) const {
  std::vector<WallPlane> planes;
  near_planes(x, reach, planes);
  faces.clear();
  for (const WallPlane& plane : planes) faces.push_back(plane.normal);
}

void WallsModule::near_planes(const Vec3& x, double reach, std::vector<WallPlane>& planes) const {
  planes.clear();
  for (std::size_t i = 0; i < walls_.size(); ++i) walls_.wall(i).near_planes(x, reach, planes);
}

// Both projections take two passes: removing one face's part can create one into another
// face meeting it at an acute angle (axis-aligned faces settle in one).
Vec3 WallsModule::free_part(const Vec3& x, double reach, Vec3 n) const {
  std::vector<Vec3> faces;
  near_faces(x, reach, faces);
  for (int pass = 0; pass < 2; ++pass)
    for (const Vec3& f : faces) {
      const double into = n.dot(f);  // < 0: n points into this face
      if (into < 0) n -= into * f;
    }
  return n;
}

// A contact-line particle (a wall particle that is also a free-surface, Dirichlet one, such
// as the toe of a surge) keeps only its velocity along the walls: its pressure is the
// ambient one, so nothing in the pressure step holds it against the wall, and the one-sided
// pressure gradient of its neighbours (higher pressure along the wall behind it) lifts it
// off once it rises above them, a growing feedback that ejected the dam-break toe at
// t ~ 0.6. Other wall particles only lose a flow into the wall (they may leave it).
// contact_line_velocity: outflow treats the contact line as those, so that a receding one
// can lift off (header: receding contact lines).
Vec3 WallsModule::free_slip_velocity(const ParticleSet& particles, int p, const Vec3& v) const {
  const Vec3& x = particles.position()[p];
  const double h = particles.spacing()[p];
  if ((particles.flags()[p] & kFreeSurface) && !contact_line_outflow_) return tangential_part(x, h, v);
  return remove_inflow(x, h, v);  // every face of an edge or corner
}

Vec3 WallsModule::tangential_part(const Vec3& x, double h, Vec3 v) const {
  std::vector<Vec3> faces;
  near_faces(x, contact_distance_ * h, faces);
  for (int pass = 0; pass < 2; ++pass)
    for (const Vec3& f : faces) v -= v.dot(f) * f;
  return v;
}

WallBoundaryCondition WallsModule::boundary_of(const ParticleSet& ps, int p) const {
  const auto i = ps.integer(wall_index_)[p];
  if (i < 0) throw Error("WallsModule::boundary_of: particle " + std::to_string(p) + " is not a wall particle");
  return walls_.properties(static_cast<std::size_t>(i)).boundary;
}

void WallsModule::add_metrics(const Simulation& sim, Metrics& m) const {
  m.set("wall_pushbacks", double(sim.comm().sum(static_cast<double>(last_pushed_))), "",
        "particles put back on the fluid side of a wall since the start (this rank count)");
  m.set("min_wall_distance", sim.comm().min(min_distance_seen_), "spacing",
        "smallest signed distance of a particle to a wall after any step so far (< 0: a particle crossed)");
}

}  // namespace ispg
