#include "mog/model/input_error.hpp"

#include <sstream>

namespace mog {

namespace {

std::string format(const std::string& source, const std::string& path, const std::string& message) {
  std::string s;
  if (!source.empty()) s += source + ": ";
  if (!path.empty()) s += path + ": ";
  return s + message;
}

}  // namespace

InputError::InputError(std::string source, std::string path, std::string message)
    : std::runtime_error(format(source, path, message)),
      source_(std::move(source)),
      path_(std::move(path)),
      message_(std::move(message)) {}

std::string format_number(double value) {
  std::ostringstream os;
  os.precision(9);
  os << value;
  return os.str();
}

InputError InputError::with_source(std::string source) const { return {std::move(source), path_, message_}; }

}  // namespace mog
