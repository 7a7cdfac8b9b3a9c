#include "mog/io/json_read.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "mog/model/input_error.hpp"

namespace mog::io {

namespace {

struct LineColumn {
  std::size_t line;
  std::size_t column;
};

LineColumn locate(std::string_view text, std::size_t byte) {
  LineColumn lc{1, 1};
  byte = std::min(byte, text.size());
  for (std::size_t i = 0; i < byte; ++i) {
    if (text[i] == '\n') {
      ++lc.line;
      lc.column = 1;
    } else {
      ++lc.column;
    }
  }
  return lc;
}

std::string where(std::size_t line, std::size_t column) {
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

std::string where(std::string_view text, std::size_t byte) {
  const LineColumn lc = locate(text, byte);
  return where(lc.line, lc.column);
}

// index of the first byte that breaks UTF-8 (RFC 3629: no overlongs, no surrogates,
// nothing above U+10FFFF), or npos.
std::size_t first_invalid_utf8(std::string_view s) {
  std::size_t i = 0;
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  while (i < s.size()) {
    const unsigned char c = byte(i);
    if (c < 0x80) {
      ++i;
      continue;
    }
    std::size_t len = 0;
    unsigned char lo = 0x80;
    unsigned char hi = 0xBF;
    if (c >= 0xC2 && c <= 0xDF) {
      len = 2;
    } else if (c >= 0xE0 && c <= 0xEF) {
      len = 3;
      if (c == 0xE0) lo = 0xA0;
      if (c == 0xED) hi = 0x9F;
    } else if (c >= 0xF0 && c <= 0xF4) {
      len = 4;
      if (c == 0xF0) lo = 0x90;
      if (c == 0xF4) hi = 0x8F;
    } else {
      return i;
    }
    if (i + len > s.size()) return i;
    if (byte(i + 1) < lo || byte(i + 1) > hi) return i;
    for (std::size_t k = 2; k < len; ++k) {
      if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return i;
    }
    i += len;
  }
  return std::string_view::npos;
}

// builds the document while rejecting duplicate keys and deep nesting; nlohmann's own
// parser would silently keep the last of two equal keys.
class StrictSax : public nlohmann::json_sax<Json> {
 public:
  Json root;
  std::string error;  // empty when fine
  std::size_t error_byte = 0;
  bool syntax_error = false;

  bool null() override { return add(Json(nullptr)); }
  bool boolean(bool v) override { return add(Json(v)); }
  bool number_integer(number_integer_t v) override { return add(Json(v)); }
  bool number_unsigned(number_unsigned_t v) override { return add(Json(v)); }
  bool number_float(number_float_t v, const string_t&) override { return add(Json(v)); }
  bool string(string_t& v) override { return add(Json(std::move(v))); }
  bool binary(binary_t&) override { return fail("binary values are not JSON"); }
  bool start_object(std::size_t) override { return open(Json::object()); }
  bool start_array(std::size_t) override { return open(Json::array()); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }
  bool key(string_t& k) override {
    Json& top = *stack_.back().value;
    if (top.contains(k)) return fail("duplicate key \"" + k + "\"" + at(path_key(current_path(), k)));
    pending_key_ = std::move(k);
    return true;
  }
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& ex) override {
    syntax_error = true;
    error_byte = position;
    // what() is "[json.exception.parse_error.N] parse error at line L, column C: " and the
    // description; the position is the error's, kept apart.
    const std::string what = ex.what();
    const std::size_t colon = what.find(": ");
    error = colon == std::string::npos ? what : what.substr(colon + 2);
    return false;
  }

 private:
  struct Frame {
    Json* value;
    std::string path;
  };
  std::vector<Frame> stack_;
  std::string pending_key_;
  bool have_root_ = false;

  static std::string at(const std::string& path) { return path.empty() ? "" : " at " + path; }

  std::string current_path() const { return stack_.empty() ? std::string() : stack_.back().path; }

  bool fail(std::string message) {
    error = std::move(message);
    return false;
  }

  // where the next value goes, and its path.
  Json* place(Json v, std::string& path) {
    if (stack_.empty()) {
      root = std::move(v);
      have_root_ = true;
      path.clear();
      return &root;
    }
    Frame& top = stack_.back();
    if (top.value->is_array()) {
      path = path_index(top.path, top.value->size());
      top.value->push_back(std::move(v));
      return &top.value->back();
    }
    path = path_key(top.path, pending_key_);
    auto [it, inserted] = top.value->emplace(pending_key_, std::move(v));
    return &it.value();
  }

  bool add(Json v) {
    std::string path;
    place(std::move(v), path);
    return true;
  }

  bool open(Json v) {
    std::string path;
    Json* slot = place(std::move(v), path);
    if (stack_.size() >= kMaxJsonDepth) {
      return fail("nesting deeper than " + std::to_string(kMaxJsonDepth) + " levels" + at(path));
    }
    stack_.push_back({slot, std::move(path)});
    return true;
  }

  bool close() {
    stack_.pop_back();
    return true;
  }
};

}  // namespace

JsonSyntaxError::JsonSyntaxError(std::string source, std::size_t line, std::size_t column, bool truncated,
                                 std::string description)
    : InputError(std::move(source), {},
                 std::string(kind_of(truncated)) + " at " + where(line, column) + ": " + description),
      line_(line),
      column_(column),
      truncated_(truncated),
      description_(std::move(description)) {}

Json parse_json(std::string_view text, const std::string& source) {
  if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // BOM
  if (const std::size_t bad = first_invalid_utf8(text); bad != std::string_view::npos) {
    throw InputError(source, {}, "not valid UTF-8: byte " + std::to_string(bad) + " (" + where(text, bad) + ")");
  }
  if (std::all_of(text.begin(), text.end(), [](char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t'; })) {
    throw InputError(source, {}, "is empty; expected a JSON document");
  }
  StrictSax sax;
  const bool ok = Json::sax_parse(text, &sax, nlohmann::detail::input_format_t::json, true);
  if (!ok || !sax.error.empty()) {
    if (sax.syntax_error) {
      // the parser stops one byte past the last it read: past the end when the text ended
      // before the document did.
      const bool truncated = sax.error_byte > text.size();
      const LineColumn lc = locate(text, sax.error_byte > 0 ? sax.error_byte - 1 : 0);
      throw JsonSyntaxError(source, lc.line, lc.column, truncated, sax.error);
    }
    throw InputError(source, {}, sax.error.empty() ? "invalid JSON" : sax.error);
  }
  return std::move(sax.root);
}

std::string path_index(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

std::string path_key(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}

std::string brief(const Json& value) {
  std::string s = value.dump(-1, ' ', false, Json::error_handler_t::replace);
  if (s.size() > 60) {
    s.resize(57);
    s += "...";
  }
  return s;
}

namespace {

std::string type_name(const Json& v) {
  if (v.is_number()) return "a number";
  if (v.is_boolean()) return "a boolean";
  if (v.is_string()) return "a string";
  if (v.is_array()) return "an array";
  if (v.is_object()) return "an object";
  return "null";
}

[[noreturn]] void wrong_type(const Json& v, const std::string& path, const char* expected) {
  throw InputError({}, path, std::string("must be ") + expected + ", got " + type_name(v) + " " + brief(v));
}

}  // namespace

const Json& require_object(const Json& v, const std::string& path) {
  if (!v.is_object()) wrong_type(v, path, "an object");
  return v;
}

const Json& require_array(const Json& v, const std::string& path) {
  if (!v.is_array()) wrong_type(v, path, "an array");
  return v;
}

const Json& require_field(const Json& obj, std::string_view key, const std::string& path) {
  const auto it = obj.find(key);
  if (it == obj.end()) throw InputError({}, path_key(path, key), "required field is missing");
  return *it;
}

const Json* optional_field(const Json& obj, std::string_view key) {
  const auto it = obj.find(key);
  return it == obj.end() ? nullptr : &*it;
}

double require_number(const Json& v, const std::string& path) {
  if (!v.is_number()) wrong_type(v, path, "a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) throw InputError({}, path, "must be a finite number, got " + brief(v));
  return d;
}

std::string require_string(const Json& v, const std::string& path) {
  if (!v.is_string()) wrong_type(v, path, "a string");
  return v.get<std::string>();
}

std::uint64_t require_uint(const Json& v, const std::string& path) {
  if (v.is_number_unsigned()) return v.get<std::uint64_t>();
  if (v.is_number_integer() && v.get<std::int64_t>() >= 0) return static_cast<std::uint64_t>(v.get<std::int64_t>());
  if (v.is_number()) throw InputError({}, path, "must be a non-negative integer, got " + brief(v));
  wrong_type(v, path, "a non-negative integer");
}

bool require_bool(const Json& v, const std::string& path) {
  if (!v.is_boolean()) wrong_type(v, path, "a boolean");
  return v.get<bool>();
}

void reject_unknown_keys(const Json& obj, std::initializer_list<std::string_view> allowed,
                         const std::string& path) {
  reject_unknown_keys(obj, std::span(allowed.begin(), allowed.size()), path);
}

void reject_unknown_keys(const Json& obj, std::span<const std::string_view> allowed, const std::string& path) {
  for (const auto& [key, value] : obj.items()) {
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::string list;
      for (std::string_view a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      throw InputError({}, path_key(path, key), "unknown field (expected one of: " + list + ")");
    }
  }
}

}  // namespace mog::io
