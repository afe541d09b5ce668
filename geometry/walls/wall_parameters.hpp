#pragma once
// Case-file keys of a wall and the factory that builds walls from them. One wall is one
// section (typically a user-named entry of a walls section, see params::add_named_sections):
//   type: plane | box | box_obstacle
//   point, normal        (plane: a point on it and the normal pointing into the fluid)
//   min, max             (box: the container holding the fluid; box_obstacle: a solid block)
//   boundary: free_slip | no_slip   (SBC 0 / 1)
//   contact_angle: degrees, 5-175, measured through the liquid   (SCA)
#include <Teuchos_ParameterList.hpp>

#include <memory>
#include <string>

#include "geometry/walls/wall.hpp"
#include "geometry/walls/wall_properties.hpp"
#include "geometry/walls/wall_set.hpp"

namespace ispg {

/// Declares the keys of one wall in `wall` (types, defaults, ranges, documentation).
void declare_wall_parameters(Teuchos::ParameterList& wall);

/// The wall described by a validated section. Throws ispg::InputError naming the wall and
/// the key for what validation cannot see: a zero normal, min >= max on some axis.
std::unique_ptr<Wall> make_wall(const Teuchos::ParameterList& wall, const std::string& name);

/// The boundary condition and contact angle of a validated section (checked again, with
/// the wall and key named, so unvalidated lists are caught too).
WallProperties make_wall_properties(const Teuchos::ParameterList& wall, const std::string& name);

/// Every wall of a section of user-named wall sections (the entries that are sublists;
/// the declaration template is skipped), in the list's order.
WallSet make_wall_set(const Teuchos::ParameterList& walls);

}  // namespace ispg
