#pragma once
// Particle storage in structure-of-arrays order with a registry of named fields.
//
// The local arrays hold the owned particles first (indices [0, num_owned())) and the
// ghost particles after them (copies of particles owned by other ranks, or periodic
// images). Every field has num_local() = num_owned() + num_ghost() entries. Modules add
// fields of their own with add_scalar/add_vector/add_integer; the built-in fields are
// available through the accessors below.
#include <string>
#include <variant>
#include <vector>

#include "framework/core/types.hpp"

namespace ispg {

/// Bits of the built-in "flags" field. Modules may use bits from kFirstModuleFlag up.
enum ParticleFlag : std::int64_t {
  kFreeSurface = 1 << 0,   ///< particle lies on the free surface (Dirichlet pressure)
  kWallContact = 1 << 1,   ///< particle is next to a wall (Neumann pressure)
  kFirstModuleFlag = 1 << 8,
};

enum class FieldType { Scalar, Vector, Integer };

/// What a field is, for output, checkpoints and `ispg describe`.
struct FieldInfo {
  std::string name;
  FieldType type = FieldType::Scalar;
  std::string unit;
  std::string description;
  bool output = true;      ///< written to the HDF5/XDMF particle output
  bool checkpoint = true;  ///< part of the full state for restart
};

struct ScalarFieldId { int index = -1; };
struct VectorFieldId { int index = -1; };
struct IntegerFieldId { int index = -1; };

class ParticleSet {
 public:
  using Storage = std::variant<std::vector<double>, std::vector<Vec3>, std::vector<std::int64_t>>;

  ParticleSet();

  // --- field registry -------------------------------------------------------------
  /// Adds a field, or returns the existing one of that name and type (so two modules
  /// may share a field). Throws if the name exists with another type.
  ScalarFieldId add_scalar(const FieldInfo& info);
  VectorFieldId add_vector(const FieldInfo& info);
  IntegerFieldId add_integer(const FieldInfo& info);

  int num_fields() const { return static_cast<int>(infos_.size()); }
  const FieldInfo& field_info(int field) const { return infos_.at(field); }
  /// Index of the field with this name, or -1.
  int find_field(const std::string& name) const;
  Storage& storage(int field) { return data_.at(field); }
  const Storage& storage(int field) const { return data_.at(field); }

  std::vector<double>& scalar(ScalarFieldId id) { return std::get<std::vector<double>>(data_[id.index]); }
  const std::vector<double>& scalar(ScalarFieldId id) const { return std::get<std::vector<double>>(data_[id.index]); }
  std::vector<Vec3>& vector(VectorFieldId id) { return std::get<std::vector<Vec3>>(data_[id.index]); }
  const std::vector<Vec3>& vector(VectorFieldId id) const { return std::get<std::vector<Vec3>>(data_[id.index]); }
  std::vector<std::int64_t>& integer(IntegerFieldId id) { return std::get<std::vector<std::int64_t>>(data_[id.index]); }
  const std::vector<std::int64_t>& integer(IntegerFieldId id) const { return std::get<std::vector<std::int64_t>>(data_[id.index]); }

  // --- built-in fields ------------------------------------------------------------
  std::vector<Vec3>& position() { return vector(position_); }
  const std::vector<Vec3>& position() const { return vector(position_); }
  std::vector<Vec3>& velocity() { return vector(velocity_); }
  const std::vector<Vec3>& velocity() const { return vector(velocity_); }
  std::vector<Vec3>& smoothed_velocity() { return vector(smoothed_velocity_); }
  const std::vector<Vec3>& smoothed_velocity() const { return vector(smoothed_velocity_); }
  std::vector<double>& pressure() { return scalar(pressure_); }
  const std::vector<double>& pressure() const { return scalar(pressure_); }
  std::vector<double>& volume() { return scalar(volume_); }
  const std::vector<double>& volume() const { return scalar(volume_); }
  std::vector<double>& mass() { return scalar(mass_); }
  const std::vector<double>& mass() const { return scalar(mass_); }
  /// Nominal particle spacing; the kernel support is the dilation parameter times it.
  std::vector<double>& spacing() { return scalar(spacing_); }
  const std::vector<double>& spacing() const { return scalar(spacing_); }
  std::vector<std::int64_t>& flags() { return integer(flags_); }
  const std::vector<std::int64_t>& flags() const { return integer(flags_); }
  std::vector<std::int64_t>& global_id() { return integer(global_id_); }
  const std::vector<std::int64_t>& global_id() const { return integer(global_id_); }

  // --- sizes ----------------------------------------------------------------------
  int num_owned() const { return num_owned_; }
  int num_ghost() const { return num_local_ - num_owned_; }
  int num_local() const { return num_local_; }
  /// Resizes to `owned` owned particles and no ghosts (new entries are zero).
  void resize_owned(int owned);
  /// Drops all ghosts.
  void clear_ghosts() { resize_local(num_owned_); }
  /// Keeps the owned particles and makes room for `ghosts` ghosts after them.
  void resize_ghosts(int ghosts) { resize_local(num_owned_ + ghosts); }

  /// Reorders the owned particles: new owned particle i is old particle order[i].
  /// `order` must be a permutation of [0, num_owned()); ghosts are dropped.
  void permute_owned(const std::vector<int>& order);
  /// Keeps the owned particles for which keep[i] is true, in order; ghosts are dropped.
  void compact_owned(const std::vector<char>& keep);
  /// Copies every field of local particle `from` of `source` to local particle `to` here.
  /// Both sets must have the same fields in the same order.
  void copy_particle(const ParticleSet& source, int from, int to);
  /// True when both sets have the same field names and types in the same order.
  bool same_layout(const ParticleSet& other) const;

 private:
  int add_field(const FieldInfo& info);
  void resize_local(int local);

  std::vector<FieldInfo> infos_;
  std::vector<Storage> data_;
  int num_owned_ = 0;
  int num_local_ = 0;
  VectorFieldId position_, velocity_, smoothed_velocity_;
  ScalarFieldId pressure_, volume_, mass_, spacing_;
  IntegerFieldId flags_, global_id_;
};

}  // namespace ispg
