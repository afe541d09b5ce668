#include "framework/params/describe.hpp"

#include <Teuchos_Array.hpp>

#include <iomanip>
#include <sstream>

#include "framework/params/declare.hpp"
#include "framework/params/parameter_spec.hpp"

namespace ispg::params {

namespace {

template <class T>
std::string array_text(const Teuchos::Array<T>& a) {
  std::ostringstream s;
  s << "[";
  for (Teuchos::Ordinal i = 0; i < a.size(); ++i) s << (i ? ", " : "") << a[i];
  s << "]";
  return s.str();
}

std::string default_text(const Teuchos::ParameterEntry& e) {
  std::ostringstream s;
  if (e.isType<double>()) s << Teuchos::getValue<double>(e);
  else if (e.isType<int>()) s << Teuchos::getValue<int>(e);
  else if (e.isType<bool>()) s << (Teuchos::getValue<bool>(e) ? "true" : "false");
  else if (e.isType<std::string>()) {
    const auto& v = Teuchos::getValue<std::string>(e);
    s << (v.empty() ? std::string("\"\"") : v);
  } else if (e.isType<Teuchos::Array<double>>()) s << array_text(Teuchos::getValue<Teuchos::Array<double>>(e));
  else if (e.isType<Teuchos::Array<std::string>>()) s << array_text(Teuchos::getValue<Teuchos::Array<std::string>>(e));
  return s.str();
}

}  // namespace

void describe(std::ostream& out, const Teuchos::ParameterList& valid, int indent) {
  const std::string pad(indent, ' ');
  for (auto it = valid.begin(); it != valid.end(); ++it) {
    const std::string& name = valid.name(it);
    const auto& e = valid.entry(it);
    const auto s = spec_of(e);
    const std::string doc = e.docString();
    if (e.isList()) {
      out << pad << name << ":";
      out << std::string(std::max<int>(1, 34 - indent - static_cast<int>(name.size())), ' ')
          << "# " << s.type_name() << (s.optional ? ", optional" : "") << ": " << doc << "\n";
      const auto& sub = Teuchos::getValue<Teuchos::ParameterList>(e);
      if (s.kind == Kind::NamedSections) {
        out << pad << "  <name>:" << std::string(std::max<int>(1, 26 - indent), ' ')
            << "# any name; each entry takes these keys\n";
        describe(out, sub.sublist(kTemplateName), indent + 4);
      } else if (s.kind == Kind::Section) {
        describe(out, sub, indent + 2);
      }
      continue;
    }
    std::ostringstream line;
    line << pad << name << ": " << default_text(e);
    std::string l = line.str();
    out << l << std::string(std::max<int>(1, 36 - static_cast<int>(l.size())), ' ') << "# " << s.type_name();
    if (!s.unit.empty()) out << " [" << s.unit << "]";
    const auto c = s.constraint_text();
    if (!c.empty()) out << " (" << c << ")";
    out << ". " << doc << "\n";
  }
}

}  // namespace ispg::params
