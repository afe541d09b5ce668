#include "geometry/walls/wall_parameters.hpp"

#include <Teuchos_Array.hpp>

#include <sstream>

#include "framework/core/error.hpp"
#include "framework/params/declare.hpp"
#include "geometry/walls/box_obstacle_wall.hpp"
#include "geometry/walls/box_wall.hpp"
#include "geometry/walls/plane_wall.hpp"

namespace ispg {

void declare_wall_parameters(Teuchos::ParameterList& w) {
  using namespace params;
  add_choice(w, "type", "plane", {"plane", "box", "box_obstacle"},
             "Shape of the wall: an infinite plane, a box container holding the fluid inside, or "
             "a box obstacle with the fluid outside");
  add_real_array(w, "point", {0, 0, 0}, "length", "plane: a point on the plane", 3);
  add_real_array(w, "normal", {0, 0, 1}, "1",
                 "plane: normal pointing into the fluid (any nonzero length)", 3);
  add_real_array(w, "min", {0, 0, 0}, "length", "box, box_obstacle: lower corner", 3);
  add_real_array(w, "max", {1, 1, 1}, "length", "box, box_obstacle: upper corner", 3);
  add_choice(w, "boundary", "no_slip", {"free_slip", "no_slip"},
             "Boundary condition for the fluid velocity at the wall (SBC 0 free slip, 1 no slip)");
  add_real(w, "contact_angle", 90.0, "degree",
           "Static contact angle of the liquid on the wall, measured through the liquid (SCA)",
           kMinContactAngleDeg, kMaxContactAngleDeg);
}

namespace {

Vec3 read_vec3(const Teuchos::ParameterList& w, const std::string& wall_name, const std::string& key) {
  const auto& a = w.get<Teuchos::Array<double>>(key);
  if (a.size() != 3) {
    std::ostringstream s;
    s << "wall '" << wall_name << "', key '" << key << "': " << a.size()
      << " numbers given; give three (x, y, z)";
    throw InputError(s.str());
  }
  return Vec3(a[0], a[1], a[2]);
}

}  // namespace

std::unique_ptr<Wall> make_wall(const Teuchos::ParameterList& w, const std::string& name) {
  const std::string type = w.get<std::string>("type");
  if (type == "plane") return std::make_unique<PlaneWall>(name, read_vec3(w, name, "point"),
                                                          read_vec3(w, name, "normal"));
  if (type == "box")
    return std::make_unique<BoxWall>(name, read_vec3(w, name, "min"), read_vec3(w, name, "max"));
  if (type == "box_obstacle")
    return std::make_unique<BoxObstacleWall>(name, read_vec3(w, name, "min"),
                                             read_vec3(w, name, "max"));
  throw InputError("wall '" + name + "', key 'type': unknown type '" + type +
                   "'; valid types are plane, box, box_obstacle");
}

WallProperties make_wall_properties(const Teuchos::ParameterList& w, const std::string& name) {
  WallProperties p;
  p.name = name;
  const std::string boundary = w.get<std::string>("boundary");
  if (boundary == "free_slip") {
    p.boundary = WallBoundaryCondition::free_slip;
  } else if (boundary == "no_slip") {
    p.boundary = WallBoundaryCondition::no_slip;
  } else {
    throw InputError("wall '" + name + "', key 'boundary': unknown condition '" + boundary +
                     "'; valid conditions are free_slip, no_slip");
  }
  p.contact_angle_deg = w.get<double>("contact_angle");
  check_wall_properties(p);
  return p;
}

WallSet make_wall_set(const Teuchos::ParameterList& walls) {
  WallSet set;
  for (auto it = walls.begin(); it != walls.end(); ++it) {
    const std::string& name = walls.name(it);
    if (name == params::kTemplateName || !walls.isSublist(name)) continue;
    const auto& w = walls.sublist(name);
    set.add(make_wall(w, name), make_wall_properties(w, name));
  }
  return set;
}

}  // namespace ispg
