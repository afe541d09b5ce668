#pragma once
// What the command line adds to a case file.
#include <string>
#include <vector>

namespace ispg {

struct RunOptions {
  std::string case_file;
  std::string output_dir;               ///< overrides output.directory
  std::vector<std::string> overrides;   ///< --set key.path=value
  long max_steps = -1;                  ///< overrides time.max_steps when >= 0
  bool no_output = false;               ///< no files at all (particles, checkpoints, history, summary)
  std::string restart_file;             ///< continue from this checkpoint
  std::string progress;                 ///< overrides output.progress when set
};

}  // namespace ispg
