#include "framework/params/declare.hpp"

#include <Teuchos_Array.hpp>

#include "framework/params/parameter_spec.hpp"

namespace ispg::params {

namespace {
Teuchos::RCP<ParameterSpec> spec(Kind kind) {
  auto s = Teuchos::rcp(new ParameterSpec());
  s->kind = kind;
  return s;
}
}  // namespace

void add_real(Teuchos::ParameterList& list, const std::string& name, double default_value,
              const std::string& unit, const std::string& doc, double min, double max) {
  auto s = spec(Kind::Real);
  s->unit = unit;
  s->min = min;
  s->max = max;
  list.set(name, default_value, doc, s);
}

void add_integer(Teuchos::ParameterList& list, const std::string& name, int default_value,
                 const std::string& doc, int min, int max) {
  auto s = spec(Kind::Integer);
  if (min != std::numeric_limits<int>::min()) s->min = min;
  if (max != std::numeric_limits<int>::max()) s->max = max;
  list.set(name, default_value, doc, s);
}

void add_boolean(Teuchos::ParameterList& list, const std::string& name, bool default_value,
                 const std::string& doc) {
  list.set(name, default_value, doc, spec(Kind::Boolean));
}

void add_text(Teuchos::ParameterList& list, const std::string& name,
              const std::string& default_value, const std::string& doc) {
  list.set(name, default_value, doc, spec(Kind::Text));
}

void add_choice(Teuchos::ParameterList& list, const std::string& name,
                const std::string& default_value, const std::vector<std::string>& choices,
                const std::string& doc) {
  auto s = spec(Kind::Choice);
  s->choices = choices;
  list.set(name, default_value, doc, s);
}

void add_file(Teuchos::ParameterList& list, const std::string& name,
              const std::string& default_value, const std::string& doc) {
  list.set(name, default_value, doc, spec(Kind::File));
}

void add_real_array(Teuchos::ParameterList& list, const std::string& name,
                    const std::vector<double>& default_value, const std::string& unit,
                    const std::string& doc, int size, double min, double max) {
  auto s = spec(Kind::RealArray);
  s->unit = unit;
  s->array_size = size;
  s->min = min;
  s->max = max;
  list.set(name, Teuchos::Array<double>(default_value.begin(), default_value.end()), doc, s);
}

void add_text_array(Teuchos::ParameterList& list, const std::string& name,
                    const std::vector<std::string>& default_value, const std::string& doc,
                    const std::vector<std::string>& choices) {
  auto s = spec(Kind::TextArray);
  s->choices = choices;
  list.set(name, Teuchos::Array<std::string>(default_value.begin(), default_value.end()), doc, s);
}

Teuchos::ParameterList& add_section(Teuchos::ParameterList& list, const std::string& name,
                                    const std::string& doc, bool optional) {
  auto& sub = list.sublist(name, false, doc);
  auto s = spec(Kind::Section);
  s->optional = optional;
  list.getEntryRCP(name)->setValidator(s);
  return sub;
}

void add_open_section(Teuchos::ParameterList& list, const std::string& name, const std::string& doc) {
  list.sublist(name, false, doc);
  list.getEntryRCP(name)->setValidator(spec(Kind::OpenSection));
}

Teuchos::ParameterList& add_named_sections(Teuchos::ParameterList& list, const std::string& name,
                                           const std::string& doc, bool fill_defaults) {
  auto& sub = list.sublist(name, false, doc);
  auto s = spec(Kind::NamedSections);
  s->fill_defaults = fill_defaults;
  list.getEntryRCP(name)->setValidator(s);
  auto& tmpl = sub.sublist(kTemplateName, false, "one user-named entry");
  sub.getEntryRCP(kTemplateName)->setValidator(spec(Kind::Section));
  return tmpl;
}

}  // namespace ispg::params
