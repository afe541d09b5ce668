#include "framework/params/validate.hpp"

#include <Teuchos_Array.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "framework/core/error.hpp"
#include "framework/params/declare.hpp"
#include "framework/params/parameter_spec.hpp"

namespace ispg::params {

int edit_distance(const std::string& a, const std::string& b) {
  std::vector<int> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const int subst = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, subst});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

namespace {

using Teuchos::Array;
using Teuchos::ParameterEntry;
using Teuchos::ParameterList;

std::string join_path(const std::string& prefix, const std::string& name) {
  return prefix.empty() ? name : prefix + "." + name;
}

std::string value_text(const ParameterEntry& e) {
  std::ostringstream s;
  e.leftshift(s, false);
  return s.str();
}

std::string input_type(const ParameterEntry& e) {
  if (e.isList()) return "a section";
  if (e.isType<double>()) return "a real number";
  if (e.isType<int>()) return "an integer";
  if (e.isType<bool>()) return "a boolean";
  if (e.isType<std::string>()) return "a string";
  if (e.isArray()) return "a list";
  return "a value of type " + e.getAny(false).typeName();
}

class Validator {
 public:
  explicit Validator(const InputSource& source) : source_(source) {}

  void check_list(ParameterList& input, const ParameterList& valid, const std::string& prefix,
                  bool fill = true) {
    for (auto it = input.begin(); it != input.end(); ++it) {
      const std::string& name = input.name(it);
      const std::string path = join_path(prefix, name);
      const ParameterEntry* v = valid.getEntryPtr(name);
      if (!v || name == kTemplateName) {
        unknown_key(path, name, valid);
        continue;
      }
      check_entry(input, name, *v, path);
    }
    // Defaults for what the input leaves out.
    if (!fill) return;
    for (auto it = valid.begin(); it != valid.end(); ++it) {
      const std::string& name = valid.name(it);
      if (input.isParameter(name)) continue;
      const ParameterEntry& v = valid.entry(it);
      const ParameterSpec s = spec_of(v);
      if (s.optional) continue;
      if (s.kind == Kind::Section) {
        auto& sub = input.sublist(name);
        check_list(sub, Teuchos::getValue<ParameterList>(v), join_path(prefix, name));
      } else if (s.kind == Kind::OpenSection || s.kind == Kind::NamedSections) {
        input.sublist(name);
      } else {
        input.setEntry(name, v);
      }
    }
  }

  void throw_if_any() const {
    if (problems_.empty()) return;
    std::ostringstream s;
    s << (source_.file.empty() ? std::string("input") : source_.file) << ": "
      << problems_.size() << (problems_.size() == 1 ? " problem" : " problems") << " in the case";
    for (const auto& p : problems_) s << "\n  - " << p;
    s << "\n(`ispg describe` lists every valid key with its type, default and range)";
    throw InputError(s.str());
  }

 private:
  void problem(const std::string& text) { problems_.push_back(text); }

  void unknown_key(const std::string& path, const std::string& name, const ParameterList& valid) {
    std::vector<std::string> names;
    std::string best;
    int best_d = 1000;
    for (auto it = valid.begin(); it != valid.end(); ++it) {
      const std::string& n = valid.name(it);
      if (n == kTemplateName) continue;
      names.push_back(n);
      const int d = edit_distance(name, n);
      if (d < best_d) best_d = d, best = n;
    }
    std::string text = "unknown key '" + path + "'";
    if (!best.empty() && best_d <= std::max<int>(2, static_cast<int>(name.size()) / 3))
      text += " (did you mean '" + best + "'?)";
    text += "; valid keys here: ";
    for (std::size_t i = 0; i < names.size(); ++i) text += (i ? ", " : "") + names[i];
    if (names.empty()) text += "none";
    problem(text);
  }

  void wrong_type(const std::string& path, const ParameterSpec& s, const ParameterEntry& e) {
    problem("'" + path + "' must be " + article(s.type_name()) + ", got " + input_type(e) + " (" +
            value_text(e) + ")");
  }

  static std::string article(const std::string& t) {
    const bool vowel = !t.empty() && std::string("aeiou").find(t[0]) != std::string::npos;
    return std::string(vowel ? "an " : "a ") + t;
  }

  void check_range(const std::string& path, const ParameterSpec& s, double v) {
    if (std::isnan(v) || v < s.min || v > s.max)
      problem("'" + path + "' = " + std::to_string(v) + " is out of range: must be " + s.constraint_text());
  }

  void check_choice(const std::string& path, const ParameterSpec& s, const std::string& v) {
    if (s.choices.empty() || std::find(s.choices.begin(), s.choices.end(), v) != s.choices.end()) return;
    std::string text = "'" + path + "' = '" + v + "' is not valid: must be " + s.constraint_text();
    for (const auto& c : s.choices)
      if (edit_distance(v, c) <= 2) {
        text += " (did you mean '" + c + "'?)";
        break;
      }
    problem(text);
  }

  void check_entry(ParameterList& input, const std::string& name, const ParameterEntry& v,
                   const std::string& path) {
    const ParameterSpec s = spec_of(v);
    ParameterEntry& e = input.getEntry(name);
    switch (s.kind) {
      case Kind::Section:
        if (!e.isList()) return wrong_type(path, s, e);
        return check_list(input.sublist(name), Teuchos::getValue<ParameterList>(v), path);
      case Kind::OpenSection:
        if (!e.isList()) return wrong_type(path, s, e);
        return;
      case Kind::NamedSections: {
        if (!e.isList()) return wrong_type(path, s, e);
        auto& sub = input.sublist(name);
        const auto& tmpl = Teuchos::getValue<ParameterList>(v).sublist(kTemplateName);
        for (auto it = sub.begin(); it != sub.end(); ++it) {
          const std::string child = join_path(path, sub.name(it));
          if (!sub.entry(it).isList()) {
            problem("'" + child + "' must be a section");
            continue;
          }
          check_list(sub.sublist(sub.name(it)), tmpl, child, s.fill_defaults);
        }
        return;
      }
      case Kind::Real: {
        double x;
        if (e.isType<double>()) x = Teuchos::getValue<double>(e);
        else if (e.isType<int>()) x = Teuchos::getValue<int>(e);
        else return wrong_type(path, s, e);
        input.set(name, x);
        return check_range(path, s, x);
      }
      case Kind::Integer:
        if (!e.isType<int>()) return wrong_type(path, s, e);
        return check_range(path, s, Teuchos::getValue<int>(e));
      case Kind::Boolean:
        if (!e.isType<bool>()) return wrong_type(path, s, e);
        return;
      case Kind::Text:
        if (!e.isType<std::string>()) return wrong_type(path, s, e);
        return;
      case Kind::Choice:
        if (!e.isType<std::string>()) return wrong_type(path, s, e);
        return check_choice(path, s, Teuchos::getValue<std::string>(e));
      case Kind::File: {
        if (!e.isType<std::string>()) return wrong_type(path, s, e);
        const std::string f = Teuchos::getValue<std::string>(e);
        if (f.empty()) return;
        std::filesystem::path p(f);
        if (p.is_relative() && !source_.base_dir.empty()) p = std::filesystem::path(source_.base_dir) / p;
        if (!std::filesystem::exists(p)) {
          problem("'" + path + "': file '" + f + "' does not exist (looked for " + p.string() + ")");
          return;
        }
        input.set(name, std::filesystem::absolute(p).lexically_normal().string());
        return;
      }
      case Kind::RealArray: {
        Array<double> values;
        if (e.isType<Array<double>>()) values = Teuchos::getValue<Array<double>>(e);
        else if (e.isType<Array<int>>())
          for (int x : Teuchos::getValue<Array<int>>(e)) values.push_back(x);
        else if (e.isType<double>() || e.isType<int>()) {
          // One number where a fixed-size array is declared means "the same on every axis".
          const double x = e.isType<double>() ? Teuchos::getValue<double>(e) : Teuchos::getValue<int>(e);
          values.assign(std::max(1, s.array_size), x);
        } else return wrong_type(path, s, e);
        // [x] or x where a fixed-size array is declared means "x on every axis".
        if (s.array_size > 1 && values.size() == 1) values.assign(s.array_size, values[0]);
        if (s.array_size > 0 && static_cast<int>(values.size()) != s.array_size)
          problem("'" + path + "' must have " + std::to_string(s.array_size) + " entries, got " +
                  std::to_string(values.size()));
        for (double x : values) check_range(path, s, x);
        input.set(name, values);
        return;
      }
      case Kind::TextArray: {
        Array<std::string> values;
        if (e.isType<Array<std::string>>()) values = Teuchos::getValue<Array<std::string>>(e);
        else if (e.isType<std::string>()) values.push_back(Teuchos::getValue<std::string>(e));
        else return wrong_type(path, s, e);
        for (const auto& t : values) check_choice(path, s, t);
        input.set(name, values);
        return;
      }
    }
  }

  InputSource source_;
  std::vector<std::string> problems_;
};

}  // namespace

void validate_and_fill(Teuchos::ParameterList& input, const Teuchos::ParameterList& valid,
                       const InputSource& source) {
  Validator v(source);
  v.check_list(input, valid, "");
  v.throw_if_any();
}

}  // namespace ispg::params
