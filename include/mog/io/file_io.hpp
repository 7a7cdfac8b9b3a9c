#pragma once
// Reading input files and writing output files safely.

#include <string>
#include <string_view>

namespace mog::io {

/// The message of an errno value (thread-safe strerror).
std::string errno_text(int err);

/// Largest input file read: 64 MiB. A scene of 4096 objects is well under 1 MiB.
inline constexpr std::size_t kMaxInputBytes = 64u << 20;

/// The whole file ("-" reads standard input). Throws InputError naming the file when it
/// cannot be opened, is a directory, or is larger than kMaxInputBytes.
std::string read_text_file(const std::string& path);

/// Writes `content` to `path` atomically: into a temporary file in the same folder,
/// flushed, then renamed over `path`. On any failure nothing is left behind and an
/// InputError names the path and the reason.
void write_file_atomic(const std::string& path, std::string_view content);

/// Checks, without writing anything, that write_file_atomic(path) can succeed: the
/// folder exists and is writable and the path is not a folder. Throws InputError.
void ensure_writable_file(const std::string& path);

/// Creates the folder (and its parents) if missing and checks it can be written.
/// Throws InputError naming the path otherwise.
void ensure_writable_directory(const std::string& path);

}  // namespace mog::io
