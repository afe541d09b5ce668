#pragma once
// Moving one particle field between a ParticleSet and a dataset of an Hdf5File, for the
// owned particles only: scalar fields are N-element float64 datasets, vector fields N x 3
// float64, integer fields N-element int64. Shared by particle output and checkpoints so
// both store a field the same way.
#include <string>

#include "framework/output/hdf5_file.hpp"
#include "framework/particles/particle_set.hpp"

namespace ispg {

/// The lower-case word for a field type ("scalar", "vector", "integer").
const char* field_type_name(FieldType type);

/// Throws ispg::Error unless `name` can be an HDF5 dataset and an XDMF attribute name:
/// non-empty, made of letters, digits, '_', '-', '.'.
void require_storable_field_name(const std::string& name);

/// Writes the owned particles' values of field `field` as rows
/// [block.offset, block.offset + num_owned) of `dataset`; collective.
void write_particle_field(Hdf5File& file, const std::string& dataset, const ParticleSet& particles, int field,
                          const RowBlock& block);

/// Reads rows [block.offset, block.offset + block.local) of `dataset` into the first
/// block.local particles of field `field`; the set must already hold that many particles.
void read_particle_field(const Hdf5File& file, const std::string& dataset, ParticleSet& particles, int field,
                         const RowBlock& block);

/// The field type a dataset of this shape stores, or throws naming the dataset.
FieldType field_type_of(const DatasetShape& shape, const std::string& dataset, const std::string& file);

}  // namespace ispg
