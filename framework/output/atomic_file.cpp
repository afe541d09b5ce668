#include "framework/output/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "framework/core/error.hpp"

namespace ispg {

namespace {

std::string system_error_text() { return std::strerror(errno); }

/// Forces the file's data to disk so the rename cannot become visible before the data
/// (on a power loss the old file survives rather than an empty new one).
void sync_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) throw Error("could not open '" + path + "' to flush it: " + system_error_text());
  const int status = ::fsync(fd);
  ::close(fd);
  if (status != 0) throw Error("could not flush '" + path + "' to disk: " + system_error_text());
}

}  // namespace

std::string temporary_path_for(const std::string& path) { return path + ".tmp"; }

void write_file_atomically(const std::string& path, const std::string& contents) {
  const std::string temporary = temporary_path_for(path);
  std::FILE* file = std::fopen(temporary.c_str(), "wb");
  if (file == nullptr)
    throw Error("could not create '" + temporary + "' (while writing '" + path + "'): " + system_error_text());
  const std::size_t written = std::fwrite(contents.data(), 1, contents.size(), file);
  const bool write_failed = written != contents.size() || std::fflush(file) != 0;
  const bool close_failed = std::fclose(file) != 0;
  if (write_failed || close_failed) {
    std::remove(temporary.c_str());
    throw Error("could not write '" + temporary + "' (while writing '" + path + "'): " + system_error_text());
  }
  commit_file(temporary, path);
}

void commit_file(const std::string& temporary, const std::string& target) {
  sync_file(temporary);
  if (std::rename(temporary.c_str(), target.c_str()) != 0)
    throw Error("could not rename '" + temporary + "' to '" + target + "': " + system_error_text());
}

}  // namespace ispg
