#include "framework/params/parameter_spec.hpp"

#include <Teuchos_Array.hpp>

#include <sstream>

#include "framework/core/error.hpp"

namespace ispg::params {

namespace {
std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
}  // namespace

std::string ParameterSpec::type_name() const {
  switch (kind) {
    case Kind::Real: return "real";
    case Kind::Integer: return "integer";
    case Kind::Boolean: return "boolean";
    case Kind::Text: return "string";
    case Kind::Choice: return "choice";
    case Kind::File: return "file";
    case Kind::RealArray: return array_size > 0 ? "real[" + std::to_string(array_size) + "]" : "real[]";
    case Kind::TextArray: return "string[]";
    case Kind::Section: return "section";
    case Kind::OpenSection: return "section (passed through)";
    case Kind::NamedSections: return "named sections";
  }
  return "?";
}

std::string ParameterSpec::constraint_text() const {
  if (!choices.empty()) {
    std::string s = "one of: ";
    for (std::size_t i = 0; i < choices.size(); ++i) s += (i ? ", " : "") + choices[i];
    return s;
  }
  if (!has_range()) return "";
  const bool lo = min > -std::numeric_limits<double>::infinity();
  const bool hi = max < std::numeric_limits<double>::infinity();
  if (lo && hi) return "in [" + number(min) + ", " + number(max) + "]";
  if (lo) return ">= " + number(min);
  return "<= " + number(max);
}

void ParameterSpec::printDoc(const std::string& doc, std::ostream& out) const {
  out << "# " << doc;
  if (!unit.empty()) out << " [" << unit << "]";
  const auto c = constraint_text();
  if (!c.empty()) out << " (" << c << ")";
  out << "\n";
}

Teuchos::ParameterEntryValidator::ValidStringsList ParameterSpec::validStringValues() const {
  if (choices.empty()) return Teuchos::null;
  return Teuchos::rcp(new Teuchos::Array<std::string>(choices.begin(), choices.end()));
}

ParameterSpec spec_of(const Teuchos::ParameterEntry& entry) {
  auto v = entry.validator();
  if (auto* spec = dynamic_cast<const ParameterSpec*>(v.get())) return *spec;
  ParameterSpec inferred;
  if (entry.isList()) inferred.kind = Kind::OpenSection;
  else if (entry.isType<double>()) inferred.kind = Kind::Real;
  else if (entry.isType<int>()) inferred.kind = Kind::Integer;
  else if (entry.isType<bool>()) inferred.kind = Kind::Boolean;
  else if (entry.isType<Teuchos::Array<double>>()) inferred.kind = Kind::RealArray;
  else if (entry.isType<Teuchos::Array<std::string>>()) inferred.kind = Kind::TextArray;
  else inferred.kind = Kind::Text;
  if (auto sv = v.is_null() ? Teuchos::null : v->validStringValues(); !sv.is_null()) {
    inferred.kind = Kind::Choice;
    inferred.choices.assign(sv->begin(), sv->end());
  }
  return inferred;
}

}  // namespace ispg::params
