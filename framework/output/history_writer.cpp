#include "framework/output/history_writer.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <set>

#include "framework/core/error.hpp"
#include "framework/output/atomic_file.hpp"
#include "framework/output/root_task.hpp"

namespace ispg {

namespace {

void require_valid_columns(const std::vector<std::string>& columns, const std::string& path) {
  std::set<std::string> seen;
  for (const std::string& column : columns) {
    const bool bad_character = column.find_first_of(",\"\r\n") != std::string::npos;
    if (column.empty() || bad_character || column == "time" || !seen.insert(column).second)
      throw Error("history '" + path + "': column name '" + column +
                  "' is not valid; names must be non-empty, unique, not \"time\" (always the first column), "
                  "and free of commas, quotes and line breaks");
  }
}

/// The time in the first field of a data row, or nothing for a line that is not one
/// (such as a row cut short by a crash).
std::optional<double> row_time(const std::string& line) {
  const std::size_t comma = line.find(',');
  const std::string first = line.substr(0, comma);
  if (first.empty()) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double time = std::strtod(first.c_str(), &end);
  if (end != first.c_str() + first.size() || errno == ERANGE) return std::nullopt;
  return time;
}

/// The kept part of an existing history for a restart at `restart_time`: its header and
/// the complete rows with time <= restart_time. Returns nothing if there is no file.
std::optional<std::string> kept_history(const std::string& path, const std::string& header, double restart_time,
                                        std::size_t num_fields) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream contents;
  contents << in.rdbuf();
  const std::string text = contents.str();
  std::vector<std::string> lines;
  std::size_t start = 0;
  // Only lines ended by a line break are complete: text after the last one is a row cut
  // short by a crash and is dropped.
  for (std::size_t end = text.find('\n'); end != std::string::npos; end = text.find('\n', start)) {
    lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  if (lines.empty() || lines.front() != header)
    throw Error("history '" + path + "' cannot be continued: its header is\n  " +
                (lines.empty() ? std::string("(none)") : lines.front()) + "\nbut this run writes\n  " + header +
                "\n(move the old file away, or restart with the same modules and history columns)");
  std::string kept = header + "\n";
  for (std::size_t i = 1; i < lines.size(); ++i) {
    std::size_t fields = 1;
    for (const char c : lines[i]) fields += c == ',' ? 1 : 0;
    const std::optional<double> time = row_time(lines[i]);
    if (fields == num_fields && time && *time <= restart_time) kept += lines[i] + "\n";
  }
  return kept;
}

}  // namespace

HistoryWriter::HistoryWriter(const std::string& path, std::vector<std::string> columns, const Communicator& comm,
                             std::optional<double> restart_time)
    : path_(path), columns_(std::move(columns)), comm_(comm) {
  require_valid_columns(columns_, path_);
  run_on_root(comm_, [&] {
    const std::string head = header();
    std::optional<std::string> kept;
    if (restart_time) kept = kept_history(path_, head, *restart_time, columns_.size() + 1);
    // Rewritten atomically: a crash now must not lose the history kept so far.
    write_file_atomically(path_, kept ? *kept : head + "\n");
    file_ = std::fopen(path_.c_str(), "a");
    if (file_ == nullptr)
      throw Error("history: could not open '" + path_ + "' for appending: " + std::strerror(errno));
  });
}

HistoryWriter::~HistoryWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

std::string HistoryWriter::header() const {
  std::string line = "time";
  for (const std::string& column : columns_) line += "," + column;
  return line;
}

void HistoryWriter::write_row(double time, const std::vector<double>& values) {
  if (values.size() != columns_.size())
    throw Error("history '" + path_ + "': a row has " + std::to_string(values.size()) + " values for " +
                std::to_string(columns_.size()) + " columns (" + header() + ", time given separately)");
  run_on_root(comm_, [&] {
    std::string line;
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", time);
    line += buffer;
    for (const double v : values) {
      std::snprintf(buffer, sizeof buffer, ",%.17g", v);
      line += buffer;
    }
    line += '\n';
    if (std::fputs(line.c_str(), file_) < 0 || std::fflush(file_) != 0)
      throw Error("history: could not write to '" + path_ + "': " + std::strerror(errno));
  });
}

}  // namespace ispg
