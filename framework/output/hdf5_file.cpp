#include "framework/output/hdf5_file.hpp"

#include <hdf5.h>

#include <algorithm>
#include <filesystem>
#include <type_traits>
#include <utility>

#include "framework/core/error.hpp"

namespace ispg {

static_assert(std::is_same_v<hid_t, std::int64_t>,
              "hdf5_file.hpp stores the file id as int64_t, which is hid_t in HDF5 1.10");

namespace {

/// Owns one HDF5 identifier and closes it with the matching H5?close function.
class Id {
 public:
  Id(hid_t id, herr_t (*closer)(hid_t)) : id_(id), closer_(closer) {}
  ~Id() {
    if (id_ >= 0) closer_(id_);
  }
  Id(Id&& other) noexcept : id_(std::exchange(other.id_, -1)), closer_(other.closer_) {}
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  Id& operator=(Id&&) = delete;
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*closer_)(hid_t);
};

[[noreturn]] void fail(const std::string& what, const std::string& path) {
  throw Error("HDF5: could not " + what + " in file '" + path + "'");
}

hid_t checked(hid_t id, const std::string& what, const std::string& path) {
  if (id < 0) fail(what, path);
  return id;
}

void checked_status(herr_t status, const std::string& what, const std::string& path) {
  if (status < 0) fail(what, path);
}

/// Dataset and group creation property lists that remember link creation order, so
/// dataset_names() lists fields in the order they were written.
Id ordered_group_plist(const std::string& path) {
  Id plist(checked(H5Pcreate(H5P_GROUP_CREATE), "create a group property list", path), H5Pclose);
  checked_status(H5Pset_link_creation_order(plist.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED),
                 "track link creation order", path);
  return plist;
}

Id collective_transfer(const std::string& path) {
  Id dxpl(checked(H5Pcreate(H5P_DATASET_XFER), "create a transfer property list", path), H5Pclose);
  checked_status(H5Pset_dxpl_mpio(dxpl.get(), H5FD_MPIO_COLLECTIVE), "request collective I/O", path);
  return dxpl;
}

/// The file and memory dataspaces of one rank's block: a hyperslab of `block.local` rows
/// starting at `block.offset`, or an empty selection on a rank with nothing to move.
struct BlockSpaces {
  Id file_space;
  Id memory_space;
};

BlockSpaces block_spaces(hid_t dataset, int columns, const RowBlock& block, const std::string& what,
                         const std::string& path) {
  const int rank = columns == 0 ? 1 : 2;
  const hsize_t cols = columns == 0 ? 1 : static_cast<hsize_t>(columns);
  const hsize_t start[2] = {static_cast<hsize_t>(block.offset), 0};
  const hsize_t count[2] = {static_cast<hsize_t>(block.local), cols};
  BlockSpaces spaces{Id(checked(H5Dget_space(dataset), "get the dataspace of " + what, path), H5Sclose),
                     Id(checked(H5Screate_simple(rank, count, nullptr), "create a memory dataspace for " + what, path),
                        H5Sclose)};
  if (block.local > 0) {
    checked_status(H5Sselect_hyperslab(spaces.file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr),
                   "select rows of " + what, path);
  } else {
    checked_status(H5Sselect_none(spaces.file_space.get()), "select no rows of " + what, path);
    checked_status(H5Sselect_none(spaces.memory_space.get()), "select no rows of " + what, path);
  }
  return spaces;
}

void check_block(const RowBlock& block, const std::string& dataset, const std::string& path) {
  if (block.offset < 0 || block.local < 0 || block.offset + block.local > block.global)
    throw Error("HDF5: rows [" + std::to_string(block.offset) + ", " + std::to_string(block.offset + block.local) +
                ") of dataset '" + dataset + "' lie outside its " + std::to_string(block.global) +
                " rows in file '" + path + "'");
}

void write_block(hid_t file, const std::string& path, const std::string& dataset, hid_t file_type,
                 hid_t memory_type, const void* data, int columns, const RowBlock& block) {
  check_block(block, dataset, path);
  const int rank = columns == 0 ? 1 : 2;
  const hsize_t dims[2] = {static_cast<hsize_t>(block.global), columns == 0 ? 1 : static_cast<hsize_t>(columns)};
  Id space(checked(H5Screate_simple(rank, dims, nullptr), "create the dataspace of '" + dataset + "'", path),
           H5Sclose);
  Id dset(checked(H5Dcreate2(file, dataset.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                  "create dataset '" + dataset + "'", path),
          H5Dclose);
  // A dataset with no rows has no storage: a collective write to it fails in HDF5 1.10
  // ("addr overflow"), and there is nothing to write.
  if (block.global == 0) return;
  BlockSpaces spaces = block_spaces(dset.get(), columns, block, "'" + dataset + "'", path);
  Id dxpl = collective_transfer(path);
  // HDF5 rejects a null buffer even for an empty selection in some versions.
  const char dummy = 0;
  const void* buffer = data != nullptr ? data : &dummy;
  checked_status(H5Dwrite(dset.get(), memory_type, spaces.memory_space.get(), spaces.file_space.get(), dxpl.get(),
                          buffer),
                 "write dataset '" + dataset + "'", path);
}

void read_block(hid_t file, const std::string& path, const std::string& dataset, hid_t memory_type, void* data,
                int columns, const RowBlock& block) {
  check_block(block, dataset, path);
  Id dset(checked(H5Dopen2(file, dataset.c_str(), H5P_DEFAULT), "open dataset '" + dataset + "'", path), H5Dclose);
  Id space(checked(H5Dget_space(dset.get()), "get the dataspace of '" + dataset + "'", path), H5Sclose);
  const int ndims = H5Sget_simple_extent_ndims(space.get());
  hsize_t dims[2] = {0, 0};
  const int expected_ndims = columns == 0 ? 1 : 2;
  if (ndims == expected_ndims) H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  const bool matches = ndims == expected_ndims && dims[0] == static_cast<hsize_t>(block.global) &&
                       (columns == 0 || dims[1] == static_cast<hsize_t>(columns));
  if (!matches) {
    std::string found = std::to_string(ndims) + "-dimensional";
    if (ndims == 1 || ndims == 2) {
      H5Sget_simple_extent_dims(space.get(), dims, nullptr);
      found += " with " + std::to_string(dims[0]) + " rows";
      if (ndims == 2) found += " x " + std::to_string(dims[1]) + " columns";
    }
    const std::string expected = columns == 0 ? "one-dimensional with " + std::to_string(block.global) + " rows"
                                              : std::to_string(block.global) + " rows x " +
                                                    std::to_string(columns) + " columns";
    throw Error("HDF5: dataset '" + dataset + "' in file '" + path + "' is " + found + "; expected " + expected);
  }
  if (block.global == 0) return;  // nothing stored, nothing to read (see write_block)
  BlockSpaces spaces = block_spaces(dset.get(), columns, block, "'" + dataset + "'", path);
  Id dxpl = collective_transfer(path);
  char dummy = 0;
  void* buffer = data != nullptr ? data : &dummy;
  checked_status(H5Dread(dset.get(), memory_type, spaces.memory_space.get(), spaces.file_space.get(), dxpl.get(),
                         buffer),
                 "read dataset '" + dataset + "'", path);
}

Id open_object(hid_t file, const std::string& object, const std::string& path) {
  return Id(checked(H5Oopen(file, object.c_str(), H5P_DEFAULT), "open object '" + object + "'", path), H5Oclose);
}

void write_scalar_attribute(hid_t file, const std::string& path, const std::string& object, const std::string& name,
                            hid_t file_type, hid_t memory_type, const void* value) {
  const std::string what = "attribute '" + name + "' of '" + object + "'";
  Id target = open_object(file, object, path);
  const htri_t exists = H5Aexists(target.get(), name.c_str());
  checked_status(exists < 0 ? -1 : 0, "look up " + what, path);
  if (exists > 0) checked_status(H5Adelete(target.get(), name.c_str()), "replace " + what, path);
  Id space(checked(H5Screate(H5S_SCALAR), "create the dataspace of " + what, path), H5Sclose);
  Id attribute(checked(H5Acreate2(target.get(), name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                       "create " + what, path),
               H5Aclose);
  checked_status(H5Awrite(attribute.get(), memory_type, value), "write " + what, path);
}

Id open_attribute(hid_t file, const std::string& path, const std::string& object, const std::string& name) {
  Id target = open_object(file, object, path);
  const htri_t exists = H5Aexists(target.get(), name.c_str());
  if (exists <= 0)
    throw Error("HDF5: '" + object + "' in file '" + path + "' has no attribute '" + name + "'");
  return Id(checked(H5Aopen(target.get(), name.c_str(), H5P_DEFAULT), "open attribute '" + name + "'", path),
            H5Aclose);
}

/// A fixed-length, null-padded string type of `size` bytes (at least 1: HDF5 rejects 0).
Id fixed_string_type(std::size_t size, const std::string& path) {
  Id type(checked(H5Tcopy(H5T_C_S1), "create a string type", path), H5Tclose);
  checked_status(H5Tset_size(type.get(), std::max<std::size_t>(size, 1)), "size a string type", path);
  checked_status(H5Tset_strpad(type.get(), H5T_STR_NULLPAD), "pad a string type", path);
  return type;
}

std::string trim_padding(const char* data, std::size_t size) {
  std::size_t length = 0;
  while (length < size && data[length] != '\0') ++length;
  return std::string(data, length);
}

herr_t collect_dataset_name(hid_t group, const char* name, const H5L_info_t* /*info*/, void* names) {
  const hid_t object = H5Oopen(group, name, H5P_DEFAULT);
  if (object < 0) return -1;
  const bool is_dataset = H5Iget_type(object) == H5I_DATASET;
  H5Oclose(object);
  if (is_dataset) static_cast<std::vector<std::string>*>(names)->emplace_back(name);
  return 0;
}

}  // namespace

// --- RowBlock -------------------------------------------------------------------------

RowBlock RowBlock::from_local_counts(long long local, const Communicator& comm) {
  RowBlock block;
  block.local = local;
  MPI_Exscan(&local, &block.offset, 1, MPI_LONG_LONG, MPI_SUM, comm.raw());
  if (comm.rank() == 0) block.offset = 0;  // MPI_Exscan leaves rank 0's result undefined
  block.global = comm.sum(local);
  return block;
}

RowBlock RowBlock::all_on_root(long long rows, const Communicator& comm) {
  return RowBlock{0, comm.is_root() ? rows : 0, rows};
}

RowBlock RowBlock::everything(long long rows) { return RowBlock{0, rows, rows}; }

// --- Hdf5File -------------------------------------------------------------------------

Hdf5File::Hdf5File(const std::string& path, Mode mode, const Communicator& comm) : path_(path), comm_(comm) {
  if (mode == Mode::ReadOnly && !std::filesystem::exists(path))
    throw Error("HDF5: file '" + path + "' does not exist");
  Id fapl(checked(H5Pcreate(H5P_FILE_ACCESS), "create a file access property list", path), H5Pclose);
  checked_status(H5Pset_fapl_mpio(fapl.get(), comm.raw(), MPI_INFO_NULL), "select the MPI-IO driver", path);
  // Metadata reads and writes collective: one rank touches the disk, the others get
  // the result by broadcast, which scales to many ranks.
  checked_status(H5Pset_all_coll_metadata_ops(fapl.get(), true), "request collective metadata reads", path);
  checked_status(H5Pset_coll_metadata_write(fapl.get(), true), "request collective metadata writes", path);
  if (mode == Mode::CreateTruncate) {
    Id fcpl(checked(H5Pcreate(H5P_FILE_CREATE), "create a file creation property list", path), H5Pclose);
    checked_status(H5Pset_link_creation_order(fcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED),
                   "track link creation order", path);
    file_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get());
  } else {
    file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl.get());
  }
  if (comm_.any(file_ < 0)) {
    if (file_ >= 0) H5Fclose(file_);
    file_ = -1;
    throw Error("HDF5: could not " + std::string(mode == Mode::CreateTruncate ? "create" : "open") + " file '" +
                path + "' (does the directory exist and is it writable? is it an HDF5 file?)");
  }
}

Hdf5File::~Hdf5File() {
  if (file_ >= 0) H5Fclose(file_);
}

void Hdf5File::close() {
  if (file_ < 0) return;
  const herr_t status = H5Fclose(file_);
  file_ = -1;
  if (comm_.any(status < 0)) fail("close (flush) the file", path_);
}

void Hdf5File::create_group(const std::string& group) {
  Id gcpl = ordered_group_plist(path_);
  Id id(checked(H5Gcreate2(file_, group.c_str(), H5P_DEFAULT, gcpl.get(), H5P_DEFAULT),
                "create group '" + group + "'", path_),
        H5Gclose);
}

std::vector<std::string> Hdf5File::dataset_names(const std::string& group) const {
  Id g(checked(H5Gopen2(file_, group.c_str(), H5P_DEFAULT), "open group '" + group + "'", path_), H5Gclose);
  Id gcpl(checked(H5Gget_create_plist(g.get()), "get the creation list of group '" + group + "'", path_),
          H5Pclose);
  unsigned order_flags = 0;
  checked_status(H5Pget_link_creation_order(gcpl.get(), &order_flags), "query link order", path_);
  const H5_index_t index = (order_flags & H5P_CRT_ORDER_INDEXED) != 0 ? H5_INDEX_CRT_ORDER : H5_INDEX_NAME;
  std::vector<std::string> names;
  checked_status(H5Literate(g.get(), index, H5_ITER_INC, nullptr, collect_dataset_name, &names),
                 "list the datasets of group '" + group + "'", path_);
  return names;
}

DatasetShape Hdf5File::shape(const std::string& dataset) const {
  Id dset(checked(H5Dopen2(file_, dataset.c_str(), H5P_DEFAULT), "open dataset '" + dataset + "'", path_),
          H5Dclose);
  Id space(checked(H5Dget_space(dset.get()), "get the dataspace of '" + dataset + "'", path_), H5Sclose);
  Id type(checked(H5Dget_type(dset.get()), "get the type of '" + dataset + "'", path_), H5Tclose);
  const int ndims = H5Sget_simple_extent_ndims(space.get());
  if (ndims < 1 || ndims > 2)
    throw Error("HDF5: dataset '" + dataset + "' in file '" + path_ + "' has " + std::to_string(ndims) +
                " dimensions; expected 1 or 2");
  hsize_t dims[2] = {0, 1};
  H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  DatasetShape shape;
  shape.rows = static_cast<long long>(dims[0]);
  shape.columns = ndims == 2 ? static_cast<int>(dims[1]) : 1;
  shape.is_two_dimensional = ndims == 2;
  shape.is_integer = H5Tget_class(type.get()) == H5T_INTEGER;
  return shape;
}

void Hdf5File::write_rows(const std::string& dataset, const double* data, int columns, const RowBlock& block) {
  write_block(file_, path_, dataset, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, data, columns, block);
}

void Hdf5File::write_rows(const std::string& dataset, const std::int64_t* data, int columns,
                          const RowBlock& block) {
  write_block(file_, path_, dataset, H5T_STD_I64LE, H5T_NATIVE_INT64, data, columns, block);
}

void Hdf5File::read_rows(const std::string& dataset, double* data, int columns, const RowBlock& block) const {
  read_block(file_, path_, dataset, H5T_NATIVE_DOUBLE, data, columns, block);
}

void Hdf5File::read_rows(const std::string& dataset, std::int64_t* data, int columns,
                         const RowBlock& block) const {
  read_block(file_, path_, dataset, H5T_NATIVE_INT64, data, columns, block);
}

void Hdf5File::write_attribute(const std::string& object, const std::string& name, double value) {
  write_scalar_attribute(file_, path_, object, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value);
}

void Hdf5File::write_attribute(const std::string& object, const std::string& name, long long value) {
  const std::int64_t v = value;
  write_scalar_attribute(file_, path_, object, name, H5T_STD_I64LE, H5T_NATIVE_INT64, &v);
}

void Hdf5File::write_attribute(const std::string& object, const std::string& name, const std::string& value) {
  Id type = fixed_string_type(value.size(), path_);
  std::string padded = value;
  padded.resize(std::max<std::size_t>(value.size(), 1), '\0');
  write_scalar_attribute(file_, path_, object, name, type.get(), type.get(), padded.data());
}

bool Hdf5File::has_attribute(const std::string& object, const std::string& name) const {
  Id target = open_object(file_, object, path_);
  const htri_t exists = H5Aexists(target.get(), name.c_str());
  if (exists < 0) fail("look up attribute '" + name + "' of '" + object + "'", path_);
  return exists > 0;
}

double Hdf5File::read_double_attribute(const std::string& object, const std::string& name) const {
  Id attribute = open_attribute(file_, path_, object, name);
  double value = 0;
  checked_status(H5Aread(attribute.get(), H5T_NATIVE_DOUBLE, &value), "read attribute '" + name + "'", path_);
  return value;
}

long long Hdf5File::read_integer_attribute(const std::string& object, const std::string& name) const {
  Id attribute = open_attribute(file_, path_, object, name);
  std::int64_t value = 0;
  checked_status(H5Aread(attribute.get(), H5T_NATIVE_INT64, &value), "read attribute '" + name + "'", path_);
  return value;
}

std::string Hdf5File::read_string_attribute(const std::string& object, const std::string& name) const {
  Id attribute = open_attribute(file_, path_, object, name);
  Id type(checked(H5Aget_type(attribute.get()), "get the type of attribute '" + name + "'", path_), H5Tclose);
  if (H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) > 0)
    throw Error("HDF5: attribute '" + name + "' of '" + object + "' in file '" + path_ +
                "' is not a fixed-length string");
  const std::size_t size = H5Tget_size(type.get());
  std::string buffer(size, '\0');
  checked_status(H5Aread(attribute.get(), type.get(), buffer.data()), "read attribute '" + name + "'", path_);
  return trim_padding(buffer.data(), size);
}

void Hdf5File::write_strings(const std::string& dataset, const std::vector<std::string>& values) {
  std::size_t width = 1;
  for (const auto& v : values) width = std::max(width, v.size());
  std::string packed(width * values.size(), '\0');
  for (std::size_t i = 0; i < values.size(); ++i) std::copy(values[i].begin(), values[i].end(), &packed[i * width]);
  Id type = fixed_string_type(width, path_);
  write_block(file_, path_, dataset, type.get(), type.get(), packed.empty() ? nullptr : packed.data(), 0,
              RowBlock::all_on_root(static_cast<long long>(values.size()), comm_));
}

std::vector<std::string> Hdf5File::read_strings(const std::string& dataset) const {
  const DatasetShape s = shape(dataset);
  Id dset(checked(H5Dopen2(file_, dataset.c_str(), H5P_DEFAULT), "open dataset '" + dataset + "'", path_),
          H5Dclose);
  Id type(checked(H5Dget_type(dset.get()), "get the type of '" + dataset + "'", path_), H5Tclose);
  if (H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) > 0 || s.is_two_dimensional)
    throw Error("HDF5: dataset '" + dataset + "' in file '" + path_ +
                "' is not a one-dimensional list of fixed-length strings");
  const std::size_t width = H5Tget_size(type.get());
  std::string packed(width * static_cast<std::size_t>(s.rows), '\0');
  read_block(file_, path_, dataset, type.get(), packed.empty() ? nullptr : packed.data(), 0,
             RowBlock::everything(s.rows));
  std::vector<std::string> values;
  values.reserve(static_cast<std::size_t>(s.rows));
  for (long long i = 0; i < s.rows; ++i)
    values.push_back(trim_padding(&packed[static_cast<std::size_t>(i) * width], width));
  return values;
}

void Hdf5File::write_replicated(const std::string& dataset, const std::vector<double>& values) {
  write_rows(dataset, values.empty() ? nullptr : values.data(), 0,
             RowBlock::all_on_root(static_cast<long long>(values.size()), comm_));
}

void Hdf5File::write_replicated(const std::string& dataset, const std::vector<std::int64_t>& values) {
  write_rows(dataset, values.empty() ? nullptr : values.data(), 0,
             RowBlock::all_on_root(static_cast<long long>(values.size()), comm_));
}

std::vector<double> Hdf5File::read_replicated_doubles(const std::string& dataset) const {
  std::vector<double> values(static_cast<std::size_t>(shape(dataset).rows));
  read_rows(dataset, values.empty() ? nullptr : values.data(), 0,
            RowBlock::everything(static_cast<long long>(values.size())));
  return values;
}

std::vector<std::int64_t> Hdf5File::read_replicated_integers(const std::string& dataset) const {
  std::vector<std::int64_t> values(static_cast<std::size_t>(shape(dataset).rows));
  read_rows(dataset, values.empty() ? nullptr : values.data(), 0,
            RowBlock::everything(static_cast<long long>(values.size())));
  return values;
}

}  // namespace ispg
