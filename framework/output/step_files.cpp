#include "framework/output/step_files.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>

namespace ispg {

std::string step_file_name(const std::string& prefix, long long step) {
  char digits[32];
  std::snprintf(digits, sizeof digits, "%06lld", step);
  return prefix + "_" + digits + ".h5";
}

long long step_of_file_name(const std::string& file_name, const std::string& prefix) {
  const std::string head = prefix + "_";
  const std::string tail = ".h5";
  if (file_name.size() <= head.size() + tail.size() || file_name.compare(0, head.size(), head) != 0 ||
      file_name.compare(file_name.size() - tail.size(), tail.size(), tail) != 0)
    return -1;
  const std::string digits = file_name.substr(head.size(), file_name.size() - head.size() - tail.size());
  // 18 digits always fit a long long.
  if (digits.size() > 18 || !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return -1;
  return std::stoll(digits);
}

std::vector<long long> steps_in_directory(const std::string& directory, const std::string& prefix) {
  std::vector<long long> steps;
  std::error_code error;
  if (!std::filesystem::is_directory(directory, error)) return steps;
  for (const auto& entry : std::filesystem::directory_iterator(directory)) {
    const long long step = step_of_file_name(entry.path().filename().string(), prefix);
    if (step >= 0 && entry.is_regular_file()) steps.push_back(step);
  }
  std::sort(steps.begin(), steps.end());
  return steps;
}

}  // namespace ispg
