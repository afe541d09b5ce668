#include "framework/particles/particle_set.hpp"

#include "framework/core/error.hpp"

namespace ispg {

namespace {
const char* type_name(FieldType t) {
  switch (t) {
    case FieldType::Scalar: return "scalar";
    case FieldType::Vector: return "vector";
    case FieldType::Integer: return "integer";
  }
  return "?";
}
}  // namespace

ParticleSet::ParticleSet() {
  position_ = add_vector({"position", FieldType::Vector, "length", "particle position", true, true});
  velocity_ = add_vector({"velocity", FieldType::Vector, "length/time",
                          "particle (unsmoothed) velocity", true, true});
  smoothed_velocity_ = add_vector({"smoothed_velocity", FieldType::Vector, "length/time",
                                   "MLS-smoothed velocity that moves the particle", true, true});
  pressure_ = add_scalar({"pressure", FieldType::Scalar, "force/area", "pressure", true, true});
  volume_ = add_scalar({"volume", FieldType::Scalar, "length^3", "particle volume (quadrature weight)", true, true});
  mass_ = add_scalar({"mass", FieldType::Scalar, "mass", "particle mass", true, true});
  spacing_ = add_scalar({"spacing", FieldType::Scalar, "length", "nominal particle spacing", false, true});
  flags_ = add_integer({"flags", FieldType::Integer, "", "bit set of ParticleFlag values", true, true});
  global_id_ = add_integer({"global_id", FieldType::Integer, "", "global particle identifier", true, true});
}

int ParticleSet::find_field(const std::string& name) const {
  for (int i = 0; i < num_fields(); ++i)
    if (infos_[i].name == name) return i;
  return -1;
}

int ParticleSet::add_field(const FieldInfo& info) {
  const int existing = find_field(info.name);
  if (existing >= 0) {
    if (infos_[existing].type != info.type)
      throw Error("field '" + info.name + "' is already registered as a " +
                  type_name(infos_[existing].type) + " field; cannot add it as a " +
                  type_name(info.type) + " field");
    return existing;
  }
  infos_.push_back(info);
  switch (info.type) {
    case FieldType::Scalar: data_.emplace_back(std::vector<double>(num_local_, 0.0)); break;
    case FieldType::Vector: data_.emplace_back(std::vector<Vec3>(num_local_, Vec3::Zero())); break;
    case FieldType::Integer: data_.emplace_back(std::vector<std::int64_t>(num_local_, 0)); break;
  }
  return num_fields() - 1;
}

ScalarFieldId ParticleSet::add_scalar(const FieldInfo& info) {
  FieldInfo i = info;
  i.type = FieldType::Scalar;
  return ScalarFieldId{add_field(i)};
}
VectorFieldId ParticleSet::add_vector(const FieldInfo& info) {
  FieldInfo i = info;
  i.type = FieldType::Vector;
  return VectorFieldId{add_field(i)};
}
IntegerFieldId ParticleSet::add_integer(const FieldInfo& info) {
  FieldInfo i = info;
  i.type = FieldType::Integer;
  return IntegerFieldId{add_field(i)};
}

void ParticleSet::resize_local(int local) {
  for (auto& d : data_) {
    std::visit(
        [local](auto& v) {
          using T = typename std::decay_t<decltype(v)>::value_type;
          if constexpr (std::is_same_v<T, Vec3>)
            v.resize(local, Vec3::Zero());
          else
            v.resize(local, T{});
        },
        d);
  }
  num_local_ = local;
}

void ParticleSet::resize_owned(int owned) {
  num_owned_ = owned;
  resize_local(owned);
}

void ParticleSet::permute_owned(const std::vector<int>& order) {
  if (static_cast<int>(order.size()) != num_owned_)
    throw Error("permute_owned: order has " + std::to_string(order.size()) + " entries for " +
                std::to_string(num_owned_) + " owned particles");
  clear_ghosts();
  for (auto& d : data_) {
    std::visit(
        [&order](auto& v) {
          auto old = v;
          for (std::size_t i = 0; i < order.size(); ++i) v[i] = old[order[i]];
        },
        d);
  }
}

void ParticleSet::compact_owned(const std::vector<char>& keep) {
  clear_ghosts();
  int kept = 0;
  for (int i = 0; i < num_owned_; ++i) {
    if (!keep[i]) continue;
    if (kept != i)
      for (auto& d : data_) std::visit([i, kept](auto& v) { v[kept] = v[i]; }, d);
    ++kept;
  }
  resize_owned(kept);
}

void ParticleSet::copy_particle(const ParticleSet& source, int from, int to) {
  for (int f = 0; f < num_fields(); ++f) {
    std::visit(
        [&](auto& dst) {
          using V = std::decay_t<decltype(dst)>;
          dst[to] = std::get<V>(source.data_[f])[from];
        },
        data_[f]);
  }
}

bool ParticleSet::same_layout(const ParticleSet& other) const {
  if (other.num_fields() != num_fields()) return false;
  for (int f = 0; f < num_fields(); ++f)
    if (infos_[f].name != other.infos_[f].name || infos_[f].type != other.infos_[f].type) return false;
  return true;
}

}  // namespace ispg
