#include "app/command_line.hpp"

#include "framework/core/error.hpp"

namespace ispg {

const char* usage_text() {
  return "usage:\n"
         "  ispg run CASE.yaml [--output DIR] [--set key.path=value ...] [--max-steps N]\n"
         "                     [--no-output] [--restart CHECKPOINT.h5] [--progress auto|bar|log|none]\n"
         "  ispg check CASE.yaml [--set key.path=value ...]   validate a case without running it\n"
         "  ispg describe [MODULE|SECTION]                    documented parameters (YAML template)\n"
         "  ispg --help | --version\n"
         "Run in parallel with: mpiexec -n N ispg run CASE.yaml\n";
}

namespace {

std::string need_value(int& i, int argc, char** argv) {
  const std::string flag = argv[i];
  if (i + 1 >= argc) throw Error("option " + flag + " needs a value\n" + usage_text());
  return argv[++i];
}

long to_count(const std::string& flag, const std::string& v) {
  try {
    std::size_t used = 0;
    const long n = std::stol(v, &used);
    if (used == v.size() && n >= 0) return n;
  } catch (const std::exception&) {
  }
  throw Error("option " + flag + ": '" + v + "' is not a non-negative integer");
}

}  // namespace

CommandLine parse_command_line(int argc, char** argv) {
  CommandLine cl;
  if (argc < 2) return cl;
  const std::string cmd = argv[1];
  if (cmd == "--help" || cmd == "-h" || cmd == "help") return cl;
  if (cmd == "--version") {
    cl.command = CommandLine::Command::Version;
    return cl;
  }
  if (cmd == "describe") {
    cl.command = CommandLine::Command::Describe;
    if (argc > 3) throw Error("describe takes at most one name\n" + std::string(usage_text()));
    if (argc == 3) cl.topic = argv[2];
    return cl;
  }
  if (cmd != "run" && cmd != "check")
    throw Error("unknown command '" + cmd + "'\n" + usage_text());
  cl.command = cmd == "run" ? CommandLine::Command::Run : CommandLine::Command::Check;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--output" || a == "-o") cl.run.output_dir = need_value(i, argc, argv);
    else if (a == "--set") cl.run.overrides.push_back(need_value(i, argc, argv));
    else if (a == "--max-steps") cl.run.max_steps = to_count(a, need_value(i, argc, argv));
    else if (a == "--no-output") cl.run.no_output = true;
    else if (a == "--restart") cl.run.restart_file = need_value(i, argc, argv);
    else if (a == "--progress") cl.run.progress = need_value(i, argc, argv);
    else if (!a.empty() && a[0] == '-') throw Error("unknown option '" + a + "'\n" + usage_text());
    else if (cl.run.case_file.empty()) cl.run.case_file = a;
    else throw Error("more than one case file given ('" + cl.run.case_file + "', '" + a + "')");
  }
  if (cl.run.case_file.empty()) throw Error(cmd + " needs a case file\n" + usage_text());
  if (!cl.run.progress.empty() && cl.run.progress != "auto" && cl.run.progress != "bar" &&
      cl.run.progress != "log" && cl.run.progress != "none")
    throw Error("--progress must be one of auto, bar, log, none; got '" + cl.run.progress + "'");
  return cl;
}

}  // namespace ispg
