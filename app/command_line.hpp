#pragma once
// Parsing of the `ispg` command line.
#include <string>
#include <vector>

#include "framework/run/run_options.hpp"

namespace ispg {

struct CommandLine {
  enum class Command { Help, Version, Describe, Check, Run } command = Command::Help;
  std::string topic;  ///< describe: module or section name (empty: everything)
  RunOptions run;     ///< run/check
};

/// Throws ispg::Error with the usage on a malformed command line.
CommandLine parse_command_line(int argc, char** argv);

const char* usage_text();

}  // namespace ispg
