#pragma once
// Basic numeric types shared by every layer of the framework.
#include <Eigen/Core>
#include <cstdint>

namespace ispg {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
/// Global particle identifier; matches Tpetra's only instantiated global ordinal (long long).
using GlobalId = long long;
/// Index of a particle in the local arrays (owned particles first, then ghosts).
using LocalIndex = int;

}  // namespace ispg
