#pragma once
// A parallel HDF5 file opened collectively by every rank of a communicator, with the few
// operations particle output and checkpoints need: distributed row-block datasets written
// and read collectively (each rank its own hyperslab), attributes, string lists, groups.
//
// This header deliberately does not include <hdf5.h>: HDF5 is a private dependency of
// ispg_framework, so only framework/output/hdf5_file.cpp sees the C API. Every call
// here is collective over the communicator the file was opened with, and every rank must
// pass the same names (and, for attributes and string lists, the same values) in the same
// order -- that is how parallel HDF5 keeps its metadata consistent.
#include <cstdint>
#include <string>
#include <vector>

#include "framework/parallel/communicator.hpp"

namespace ispg {

/// The rows [offset, offset + local) of a dataset with `global` rows that one rank owns.
struct RowBlock {
  long long offset = 0;
  long long local = 0;
  long long global = 0;

  /// Contiguous blocks in rank order: offset is the exclusive prefix sum of `local`.
  static RowBlock from_local_counts(long long local, const Communicator& comm);
  /// All `rows` on rank 0 and none elsewhere: for small data every rank knows.
  static RowBlock all_on_root(long long rows, const Communicator& comm);
  /// Every rank covers all `rows` (reading a whole dataset on every rank).
  static RowBlock everything(long long rows);
};

/// What a dataset holds: its rows, columns (1 for a one-dimensional dataset) and
/// whether its elements are integers (otherwise floating point).
struct DatasetShape {
  long long rows = 0;
  int columns = 1;
  bool is_integer = false;
  bool is_two_dimensional = false;
};

class Hdf5File {
 public:
  enum class Mode { CreateTruncate, ReadOnly };

  /// Opens (or creates) `path` on every rank of `comm`. Throws ispg::Error on every rank
  /// if any rank fails.
  Hdf5File(const std::string& path, Mode mode, const Communicator& comm);
  ~Hdf5File();
  Hdf5File(const Hdf5File&) = delete;
  Hdf5File& operator=(const Hdf5File&) = delete;

  /// Closes the file, flushing it; throws if HDF5 reports a failure. The destructor
  /// closes silently if this was not called.
  void close();
  const std::string& path() const { return path_; }
  const Communicator& comm() const { return comm_; }

  // --- groups and links ---------------------------------------------------------------
  void create_group(const std::string& group);
  /// Names of the datasets directly inside `group`, in creation order.
  std::vector<std::string> dataset_names(const std::string& group) const;
  DatasetShape shape(const std::string& dataset) const;

  // --- distributed datasets ---------------------------------------------------------
  // `columns` == 0 makes a one-dimensional dataset of block.global elements; otherwise the
  // dataset is block.global x columns. `data` holds block.local rows, row-major.
  void write_rows(const std::string& dataset, const double* data, int columns, const RowBlock& block);
  void write_rows(const std::string& dataset, const std::int64_t* data, int columns,
                  const RowBlock& block);
  /// Reads rows [block.offset, block.offset + block.local) into `data`; the dataset must
  /// have block.global rows and the given number of columns (0 = one-dimensional).
  void read_rows(const std::string& dataset, double* data, int columns, const RowBlock& block) const;
  void read_rows(const std::string& dataset, std::int64_t* data, int columns,
                 const RowBlock& block) const;

  // --- attributes (on a group or dataset) -------------------------------------------
  void write_attribute(const std::string& object, const std::string& name, double value);
  void write_attribute(const std::string& object, const std::string& name, long long value);
  void write_attribute(const std::string& object, const std::string& name, const std::string& value);
  bool has_attribute(const std::string& object, const std::string& name) const;
  double read_double_attribute(const std::string& object, const std::string& name) const;
  long long read_integer_attribute(const std::string& object, const std::string& name) const;
  std::string read_string_attribute(const std::string& object, const std::string& name) const;

  // --- small replicated data --------------------------------------------------------
  /// A one-dimensional dataset of fixed-length strings (any length; stored as a dataset,
  /// not an attribute, so there is no 64 KiB attribute limit).
  void write_strings(const std::string& dataset, const std::vector<std::string>& values);
  std::vector<std::string> read_strings(const std::string& dataset) const;
  /// Small numeric arrays every rank knows (rank 0 writes) and every rank reads whole.
  void write_replicated(const std::string& dataset, const std::vector<double>& values);
  void write_replicated(const std::string& dataset, const std::vector<std::int64_t>& values);
  std::vector<double> read_replicated_doubles(const std::string& dataset) const;
  std::vector<std::int64_t> read_replicated_integers(const std::string& dataset) const;

 private:
  std::string path_;
  Communicator comm_;
  std::int64_t file_ = -1;  ///< the hid_t of the open file (hid_t is int64_t in HDF5 1.10)
};

}  // namespace ispg
