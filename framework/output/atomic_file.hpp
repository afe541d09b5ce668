#pragma once
// Whole-file replacement that a crash can never leave half-done: the contents go to a
// temporary file in the same directory, are flushed to disk, and the temporary is renamed
// over the target (rename is atomic within one POSIX file system). Readers see the old
// file or the new one, never a mixture.
#include <string>

namespace ispg {

/// The temporary name used while `path` is being replaced.
std::string temporary_path_for(const std::string& path);

/// Replaces `path` by `contents` atomically; throws ispg::Error naming the file on failure.
void write_file_atomically(const std::string& path, const std::string& contents);

/// Flushes an existing file to disk and renames it to `target` (atomic replacement of
/// `target`); throws ispg::Error naming both files on failure.
void commit_file(const std::string& temporary, const std::string& target);

}  // namespace ispg
