#include "framework/params/case_file.hpp"

#include <Teuchos_Array.hpp>
#include <Teuchos_YamlParameterListCoreHelpers.hpp>

#include <fstream>
#include <regex>
#include <sstream>

#include "framework/core/error.hpp"
#include "framework/params/declare.hpp"
#include "framework/params/parameter_spec.hpp"

namespace ispg::params {

namespace {

// Teuchos' YAML reader wants a single top-level key, which becomes the list's name. Case
// files are friendlier without it, so the text is nested under one key before parsing;
// line numbers in parser messages are shifted back by one.
constexpr const char* kRootKey = "case";

std::string nest(const std::string& yaml) {
  std::ostringstream out;
  out << kRootKey << ":\n";
  std::istringstream in(yaml);
  std::string line;
  bool any = false;
  while (std::getline(in, line)) {
    out << "  " << line << "\n";
    if (line.find_first_not_of(" \t") != std::string::npos && line[line.find_first_not_of(" \t")] != '#')
      any = true;
  }
  return any ? out.str() : std::string();
}

std::string fix_line_numbers(const std::string& message) {
  std::regex re("line ([0-9]+)");
  std::string out;
  auto begin = std::sregex_iterator(message.begin(), message.end(), re);
  std::size_t last = 0;
  for (auto it = begin; it != std::sregex_iterator(); ++it) {
    out += message.substr(last, it->position() - last);
    out += "line " + std::to_string(std::max(1, std::stoi((*it)[1]) - 1));
    last = it->position() + it->length();
  }
  out += message.substr(last);
  // Keep the parser's first lines: the rest is its internal state.
  std::istringstream in(out);
  std::string line, kept;
  for (int i = 0; i < 4 && std::getline(in, line); ++i) kept += (i ? "\n" : "") + line;
  return kept;
}

}  // namespace

Teuchos::ParameterList read_case_string(const std::string& yaml, const std::string& name) {
  const std::string nested = nest(yaml);
  if (nested.empty()) return Teuchos::ParameterList(name);  // only comments: all defaults
  try {
    auto pl = Teuchos::getParametersFromYamlString(nested);
    Teuchos::ParameterList out(*pl);
    out.setName(name);
    return out;
  } catch (const std::exception& e) {
    throw InputError(name + ": not valid YAML: " + fix_line_numbers(e.what()));
  }
}

Teuchos::ParameterList read_case_file(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw InputError("cannot open case file '" + path + "'");
  std::stringstream text;
  text << f.rdbuf();
  return read_case_string(text.str(), path);
}

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::string cur;
  for (char c : s) {
    if (c == sep) parts.push_back(cur), cur.clear();
    else cur += c;
  }
  parts.push_back(cur);
  return parts;
}

std::vector<std::string> list_items(const std::string& value) {
  std::string v = value;
  if (!v.empty() && v.front() == '[') v.erase(0, 1);
  if (!v.empty() && v.back() == ']') v.pop_back();
  std::vector<std::string> items;
  for (auto& item : split(v, ',')) {
    const auto a = item.find_first_not_of(' '), b = item.find_last_not_of(' ');
    if (a != std::string::npos) items.push_back(item.substr(a, b - a + 1));
  }
  return items;
}

double to_real(const std::string& key, const std::string& v) {
  try {
    std::size_t used = 0;
    const double x = std::stod(v, &used);
    if (used == v.size()) return x;
  } catch (const std::exception&) {
  }
  throw InputError("--set " + key + "=" + v + ": '" + v + "' is not a real number");
}

bool to_bool(const std::string& key, const std::string& v) {
  if (v == "true" || v == "1" || v == "yes") return true;
  if (v == "false" || v == "0" || v == "no") return false;
  throw InputError("--set " + key + "=" + v + ": '" + v + "' is not a boolean (true or false)");
}

void set_guessed(Teuchos::ParameterList& target, const std::string& leaf, const std::string& value) {
  std::size_t used = 0;
  try {
    const int n = std::stoi(value, &used);
    if (used == value.size()) return static_cast<void>(target.set(leaf, n));
  } catch (const std::exception&) {
  }
  try {
    const double x = std::stod(value, &used);
    if (used == value.size()) return static_cast<void>(target.set(leaf, x));
  } catch (const std::exception&) {
  }
  if (value == "true" || value == "false") target.set(leaf, value == "true");
  else target.set(leaf, value);
}

}  // namespace

void apply_overrides(Teuchos::ParameterList& input, const Teuchos::ParameterList& valid,
                     const std::vector<std::string>& overrides) {
  for (const auto& o : overrides) {
    const auto eq = o.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError("--set '" + o + "': expected key.path=value, e.g. --set time.end_time=0.5");
    const std::string key = o.substr(0, eq), value = o.substr(eq + 1);
    const auto parts = split(key, '.');
    Teuchos::ParameterList* in = &input;
    const Teuchos::ParameterList* va = &valid;
    std::string walked;
    bool open_section = false;
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
      const auto* e = va->getEntryPtr(parts[i]);
      walked += (i ? "." : "") + parts[i];
      if (!e || !e->isList())
        throw InputError("--set " + key + ": '" + walked + "' is not a section of the case");
      const auto kind = spec_of(*e).kind;
      in = &in->sublist(parts[i]);
      va = &Teuchos::getValue<Teuchos::ParameterList>(*e);
      if (kind == Kind::OpenSection) {
        // Library-owned keys: keep the value's most likely type.
        Teuchos::ParameterList* target = in;
        for (std::size_t j = i + 1; j + 1 < parts.size(); ++j) target = &target->sublist(parts[j]);
        set_guessed(*target, parts.back(), value);
        open_section = true;
        break;
      }
      if (kind == Kind::NamedSections) {
        if (++i + 1 >= parts.size())
          throw InputError("--set " + key + ": name a key inside '" + walked + "." + parts[i] + "'");
        walked += "." + parts[i];
        in = &in->sublist(parts[i]);
        va = &va->sublist(kTemplateName);
      }
    }
    if (!open_section) {
      const std::string& leaf = parts.back();
      const auto* e = va->getEntryPtr(leaf);
      if (!e || e->isList() || leaf == kTemplateName) {
        std::string names;
        for (auto it = va->begin(); it != va->end(); ++it)
          if (va->name(it) != kTemplateName) names += (names.empty() ? "" : ", ") + va->name(it);
        throw InputError("--set " + key + ": unknown key '" + leaf + "'; valid keys here: " + names);
      }
      const auto s = spec_of(*e);
      switch (s.kind) {
        case Kind::Real: in->set(leaf, to_real(key, value)); break;
        case Kind::Integer: {
          const double x = to_real(key, value);
          if (x != static_cast<int>(x)) throw InputError("--set " + key + "=" + value + ": not an integer");
          in->set(leaf, static_cast<int>(x));
          break;
        }
        case Kind::Boolean: in->set(leaf, to_bool(key, value)); break;
        case Kind::Text: case Kind::Choice: case Kind::File: in->set(leaf, value); break;
        case Kind::RealArray: {
          Teuchos::Array<double> a;
          for (const auto& item : list_items(value)) a.push_back(to_real(key, item));
          in->set(leaf, a);
          break;
        }
        case Kind::TextArray: {
          const auto items = list_items(value);
          in->set(leaf, Teuchos::Array<std::string>(items.begin(), items.end()));
          break;
        }
        default: break;
      }
    }
  }
}

}  // namespace ispg::params
