#pragma once
// Strict JSON reading with error messages that name the source, the JSON path and the
// value. Everything here throws mog::InputError.

#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "mog/model/input_error.hpp"

namespace mog::io {

/// Insertion-ordered, so output fields keep the order they are written in.
using Json = nlohmann::ordered_json;

/// Deepest nesting of arrays and objects accepted; scenes need 4.
inline constexpr std::size_t kMaxJsonDepth = 64;

/// A JSON syntax error: where in the text (1-based line and column), whether the text
/// ended before the document did, and the parser's description of what it met. Its
/// message is "truncated JSON" or "invalid JSON", then "at line L, column C: " and the
/// description.
class JsonSyntaxError : public InputError {
 public:
  JsonSyntaxError(std::string source, std::size_t line, std::size_t column, bool truncated, std::string description);
  [[nodiscard]] std::size_t line() const { return line_; }
  [[nodiscard]] std::size_t column() const { return column_; }
  [[nodiscard]] bool truncated() const { return truncated_; }
  /// "truncated JSON" or "invalid JSON", as the message begins.
  [[nodiscard]] std::string_view kind() const { return kind_of(truncated_); }
  static std::string_view kind_of(bool truncated) { return truncated ? "truncated JSON" : "invalid JSON"; }
  [[nodiscard]] const std::string& description() const { return description_; }

 private:
  std::size_t line_;
  std::size_t column_;
  bool truncated_;
  std::string description_;
};

/// Parses `text` as one JSON document: valid UTF-8, no duplicate keys, nesting at most
/// kMaxJsonDepth, nothing but whitespace after the value. Errors name `source` and
/// where: a line and column for syntax (JsonSyntaxError), a JSON path for structure.
Json parse_json(std::string_view text, const std::string& source);

/// Path helpers: "objects" + index 2 -> "objects[2]", "objects[2]" + "pose" ->
/// "objects[2].pose".
std::string path_index(const std::string& path, std::size_t i);
std::string path_key(const std::string& path, std::string_view key);

/// A short rendering of a JSON value for messages (long values are cut).
std::string brief(const Json& value);

/// Field access on a JSON object at `path`; errors name the path and the value.
const Json& require_object(const Json& v, const std::string& path);
const Json& require_array(const Json& v, const std::string& path);
const Json& require_field(const Json& obj, std::string_view key, const std::string& path);
/// nullptr when absent.
const Json* optional_field(const Json& obj, std::string_view key);
/// A finite number (booleans are not numbers).
double require_number(const Json& v, const std::string& path);
std::string require_string(const Json& v, const std::string& path);
/// A non-negative integer (written without a fraction or exponent).
std::uint64_t require_uint(const Json& v, const std::string& path);
bool require_bool(const Json& v, const std::string& path);
/// Rejects keys outside `allowed`, listing the allowed ones.
void reject_unknown_keys(const Json& obj, std::span<const std::string_view> allowed, const std::string& path);
void reject_unknown_keys(const Json& obj, std::initializer_list<std::string_view> allowed,
                         const std::string& path);

}  // namespace mog::io
