#include "app/help_text.hpp"

#include "app/command_line.hpp"
#include "framework/core/build_info.hpp"
#include "framework/core/error.hpp"
#include "framework/modules/module.hpp"
#include "framework/params/describe.hpp"
#include "framework/run/case_schema.hpp"
#include "physics/registry.hpp"

namespace ispg {

void print_help(std::ostream& out) {
  out << "ispg " << version_string() << ": incompressible smoothed particle Galerkin simulation of\n"
      << "free-surface flow with surface tension and wall adhesion.\n\n"
      << usage_text() << "\nPhysics modules built into this executable (`modules:` in a case file):\n";
  for (const auto& m : module_registry()) out << "  " << m.name << std::string(m.name.size() < 22 ? 22 - m.name.size() : 1, ' ') << m.summary << "\n";
  if (module_registry().empty()) out << "  (none)\n";
  out << "\nCase-file sections:\n";
  const auto v = framework_valid_parameters();
  for (auto it = v.begin(); it != v.end(); ++it)
    out << "  " << v.name(it) << std::string(v.name(it).size() < 22 ? 22 - v.name(it).size() : 1, ' ')
        << v.entry(it).docString() << "\n";
  out << "  modules               Physics modules of this case; only those listed are constructed and run\n"
      << "\n`ispg describe NAME` prints the documented keys of a module or section.\n";
}

void print_version(std::ostream& out) {
  out << "ispg " << version_string() << " (commit " << git_commit() << ", " << build_type() << ")\n";
}

void print_description(std::ostream& out, const std::string& topic) {
  const auto all = case_valid_parameters(module_registry());
  if (topic.empty()) {
    out << "# Every key of a case file, with its default, type, unit, range and meaning.\n";
    params::describe(out, all);
    return;
  }
  if (const auto* m = find_module(module_registry(), topic)) {
    out << "# module " << m->name << ": " << m->summary << "\nmodules:\n  " << m->name << ":\n";
    params::describe(out, m->valid_parameters(), 4);
    return;
  }
  if (all.isSublist(topic) && topic != "modules") {
    Teuchos::ParameterList one("case");
    one.setEntry(topic, all.getEntry(topic));
    params::describe(out, one);
    return;
  }
  std::string topics;
  for (auto it = all.begin(); it != all.end(); ++it)
    if (all.name(it) != "modules") topics += (topics.empty() ? "" : ", ") + all.name(it);
  for (const auto& m : module_registry()) topics += ", " + m.name;
  throw InputError("describe: no module or section named '" + topic + "'; valid names: " + topics);
}

}  // namespace ispg
