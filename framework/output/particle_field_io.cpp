#include "framework/output/particle_field_io.hpp"

#include "framework/core/error.hpp"

namespace ispg {

// Vector fields are written straight from the std::vector<Vec3> storage as N x 3 rows.
static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles");

const char* field_type_name(FieldType type) {
  switch (type) {
    case FieldType::Scalar: return "scalar";
    case FieldType::Vector: return "vector";
    case FieldType::Integer: return "integer";
  }
  return "?";
}

void require_storable_field_name(const std::string& name) {
  bool valid = !name.empty();
  for (const char c : name)
    valid = valid && ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
                      c == '-' || c == '.');
  if (!valid)
    throw Error("field name '" + name +
                "' cannot be stored in HDF5/XDMF output; use letters, digits, '_', '-' and '.' only");
}

void write_particle_field(Hdf5File& file, const std::string& dataset, const ParticleSet& particles, int field,
                          const RowBlock& block) {
  if (block.local != particles.num_owned())
    throw Error("write_particle_field: block of " + std::to_string(block.local) + " rows for " +
                std::to_string(particles.num_owned()) + " owned particles");
  const ParticleSet::Storage& storage = particles.storage(field);
  switch (particles.field_info(field).type) {
    case FieldType::Scalar:
      file.write_rows(dataset, std::get<std::vector<double>>(storage).data(), 0, block);
      break;
    case FieldType::Vector: {
      const auto& v = std::get<std::vector<Vec3>>(storage);
      file.write_rows(dataset, v.empty() ? nullptr : v.front().data(), 3, block);
      break;
    }
    case FieldType::Integer:
      file.write_rows(dataset, std::get<std::vector<std::int64_t>>(storage).data(), 0, block);
      break;
  }
}

void read_particle_field(const Hdf5File& file, const std::string& dataset, ParticleSet& particles, int field,
                         const RowBlock& block) {
  if (block.local > particles.num_local())
    throw Error("read_particle_field: block of " + std::to_string(block.local) + " rows for " +
                std::to_string(particles.num_local()) + " local particles");
  ParticleSet::Storage& storage = particles.storage(field);
  switch (particles.field_info(field).type) {
    case FieldType::Scalar:
      file.read_rows(dataset, std::get<std::vector<double>>(storage).data(), 0, block);
      break;
    case FieldType::Vector: {
      auto& v = std::get<std::vector<Vec3>>(storage);
      file.read_rows(dataset, v.empty() ? nullptr : v.front().data(), 3, block);
      break;
    }
    case FieldType::Integer:
      file.read_rows(dataset, std::get<std::vector<std::int64_t>>(storage).data(), 0, block);
      break;
  }
}

FieldType field_type_of(const DatasetShape& shape, const std::string& dataset, const std::string& file) {
  if (!shape.is_two_dimensional) return shape.is_integer ? FieldType::Integer : FieldType::Scalar;
  if (shape.columns == 3 && !shape.is_integer) return FieldType::Vector;
  throw Error("dataset '" + dataset + "' in '" + file + "' is not a particle field: expected N (float64 or int64) "
              "or N x 3 (float64) values, found " + std::to_string(shape.rows) + " x " +
              std::to_string(shape.columns) + (shape.is_integer ? " integers" : " floats"));
}

}  // namespace ispg
