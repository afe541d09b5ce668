#pragma once
// The XDMF index of a particle output series: one XML file that lists every output step
// as a grid of a temporal collection, pointing at the heavy data in the per-step HDF5
// files. ParaView (and VisIt) open this one file and see the whole time series.
#include <string>
#include <vector>

#include "framework/particles/particle_set.hpp"

namespace ispg {

/// Where a step file keeps its data: every field as dataset "/fields/<name>", and the
/// point-cell connectivity 0, 1, ..., N-1 as dataset "/connectivity".
inline constexpr const char* kXdmfFieldGroup = "/fields";
inline constexpr const char* kXdmfConnectivityDataset = "/connectivity";
/// "/fields/<field>".
std::string xdmf_field_dataset(const std::string& field);

/// One particle field stored in a step file as dataset "/fields/<name>".
struct XdmfField {
  std::string name;
  FieldType type = FieldType::Scalar;
};

/// One output step: `num_particles` points whose coordinates are dataset
/// "/fields/position" of `hdf5_file` (a path relative to the XDMF file), with one
/// attribute per field.
struct XdmfStep {
  long long step = 0;
  double time = 0.0;
  long long num_particles = 0;
  std::string hdf5_file;
  std::vector<XdmfField> fields;  ///< not including "position", which is the geometry
};

/// The XDMF 3 document for `steps`: a temporal collection of Polyvertex grids (one point
/// per particle), XYZ geometry, a Scalar attribute per scalar or integer field and a
/// Vector attribute per vector field.
std::string xdmf_document(const std::vector<XdmfStep>& steps);

}  // namespace ispg
