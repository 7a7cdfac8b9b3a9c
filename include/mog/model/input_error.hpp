#pragma once
// The one error type for rejected input: it names where (file, JSON path), what, and
// the offending value, so a user can fix the input without reading code.

#include <stdexcept>
#include <string>

namespace mog {

/// Input that mog refuses. `source` is a file name (or "<stdin>", or a flag such as
/// "--grasp"), `path` a JSON path such as "objects[2].pose[1]" (may be empty),
/// `message` what is wrong, including the value. what() is "source: path: message".
class InputError : public std::runtime_error {
 public:
  InputError(std::string source, std::string path, std::string message);

  [[nodiscard]] const std::string& source() const { return source_; }
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] const std::string& message() const { return message_; }

  /// The same error attributed to another source (e.g. the file it was read from).
  [[nodiscard]] InputError with_source(std::string source) const;

 private:
  std::string source_;
  std::string path_;
  std::string message_;
};

/// A number as error messages show it: up to 9 significant digits ("0.005", "1e-06").
std::string format_number(double value);

}  // namespace mog
