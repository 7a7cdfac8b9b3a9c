#pragma once
// Append-only files of JSON values, one per line (JSON Lines), for results that must
// survive their writer being killed at any moment: a kill leaves every line written
// before it whole, and at most the line being written cut short, which readers skip
// and the next writer removes.

#include <string>
#include <vector>

#include "mog/io/json_read.hpp"

namespace mog::io {

/// What a JSON Lines file holds.
struct JsonLines {
  std::vector<Json> values;     ///< every complete line, in file order
  std::size_t complete_bytes = 0;  ///< length of the prefix made of complete lines
  std::size_t torn_bytes = 0;   ///< bytes after the last newline: a write cut short, not a value
};

/// Reads a JSON Lines file; a missing file holds nothing. A line is complete when it ends
/// with a newline. Throws InputError naming the file and the line when a complete line is
/// not one JSON value, or when the file cannot be read.
JsonLines read_json_lines(const std::string& path);

/// The one writer of a JSON Lines file. Holds an exclusive advisory lock (flock) on the
/// file for its lifetime, so a second writer is refused instead of interleaving lines;
/// the lock goes with the process, however it ends. Movable, not copyable.
class JsonLinesWriter {
 public:
  /// Opens `path` for appending, creating it (and making its folder entry durable).
  /// Takes the lock, then cuts a torn last line off. `existing` (if not null) receives
  /// the complete values already in the file. Throws InputError naming the path when the
  /// file cannot be opened, another process holds the lock, or a line is not JSON.
  static JsonLinesWriter open(const std::string& path, std::vector<Json>* existing = nullptr);

  /// Appends one value as one line: compact JSON (never a raw newline inside) and the
  /// newline, in a single write, then fdatasync. Throws InputError naming the path.
  void append(const Json& value);

  JsonLinesWriter(JsonLinesWriter&& other) noexcept;
  JsonLinesWriter& operator=(JsonLinesWriter&& other) noexcept;
  JsonLinesWriter(const JsonLinesWriter&) = delete;
  JsonLinesWriter& operator=(const JsonLinesWriter&) = delete;
  ~JsonLinesWriter();

 private:
  JsonLinesWriter(std::string path, int fd) : path_(std::move(path)), fd_(fd) {}
  std::string path_;
  int fd_ = -1;
};

}  // namespace mog::io
