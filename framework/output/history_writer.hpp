#pragma once
// history.csv: one row of named global quantities per call (time, kinetic energy, volume
// error, ...), for plotting a run's evolution. Rank 0 writes; every line is flushed as it
// is written, so the file is current while the run goes on and complete up to the last
// row if it crashes. Values are written with 17 significant digits, which reads back to
// the same double.
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "framework/parallel/communicator.hpp"

namespace ispg {

class HistoryWriter {
 public:
  /// Opens `path` with the header "time,<columns...>"; collective. Without
  /// `restart_time` the file is started afresh. With it (a restart from that time), an
  /// existing file keeps its header and the rows with time <= *restart_time, and new rows
  /// are appended after them, so the history of the restarted run continues without a
  /// repeated or overlapping stretch; a missing file is started afresh. Throws
  /// ispg::Error if a column name is empty, repeated, "time", or contains a comma, quote
  /// or line break, or if the existing file's header differs from this one.
  HistoryWriter(const std::string& path, std::vector<std::string> columns, const Communicator& comm,
                std::optional<double> restart_time = std::nullopt);
  ~HistoryWriter();
  HistoryWriter(const HistoryWriter&) = delete;
  HistoryWriter& operator=(const HistoryWriter&) = delete;

  /// Appends the row (time, values...); `values` has one entry per column and must be
  /// the same on every rank (rank 0's are written). Collective.
  void write_row(double time, const std::vector<double>& values);

  const std::string& path() const { return path_; }
  const std::vector<std::string>& columns() const { return columns_; }
  /// The header line, without the line break.
  std::string header() const;

 private:
  std::string path_;
  std::vector<std::string> columns_;
  Communicator comm_;
  std::FILE* file_ = nullptr;  ///< open on rank 0 only
};

}  // namespace ispg
