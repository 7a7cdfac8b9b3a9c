#include "mog/io/json_write.hpp"

namespace mog::io {

namespace {

constexpr std::size_t kInlineWidth = 100;

std::string compact(const Json& v) { return v.dump(-1, ' ', false, Json::error_handler_t::replace); }

// compact, but with a space after commas in arrays, e.g. [0.1, 0.2, 0.3].
std::string inline_array(const Json& v) {
  std::string s;
  if (v.is_array()) {
    s += '[';
    bool first = true;
    for (const Json& e : v) {
      if (!first) s += ", ";
      first = false;
      s += inline_array(e);
    }
    s += ']';
    return s;
  }
  return compact(v);
}

bool all_scalar_or_short_arrays(const Json& v) {
  for (const Json& e : v) {
    if (e.is_object()) return false;
    if (e.is_array() && !all_scalar_or_short_arrays(e)) return false;
  }
  return true;
}

void write(const Json& v, int indent, std::string& out) {
  const std::string pad(static_cast<std::size_t>(indent) * 2, ' ');
  const std::string inner(static_cast<std::size_t>(indent + 1) * 2, ' ');
  if (v.is_object()) {
    if (v.empty()) {
      out += "{}";
      return;
    }
    out += "{\n";
    bool first = true;
    for (const auto& [key, value] : v.items()) {
      if (!first) out += ",\n";
      first = false;
      out += inner + compact(Json(key)) + ": ";
      write(value, indent + 1, out);
    }
    out += "\n" + pad + "}";
    return;
  }
  if (v.is_array()) {
    if (all_scalar_or_short_arrays(v)) {
      const std::string line = inline_array(v);
      if (line.size() + static_cast<std::size_t>(indent) * 2 <= kInlineWidth || v.empty()) {
        out += line;
        return;
      }
    }
    out += "[\n";
    bool first = true;
    for (const Json& e : v) {
      if (!first) out += ",\n";
      first = false;
      out += inner;
      write(e, indent + 1, out);
    }
    out += "\n" + pad + "]";
    return;
  }
  out += compact(v);
}

}  // namespace

std::string to_pretty_json(const Json& value) {
  std::string out;
  write(value, 0, out);
  out += '\n';
  return out;
}

}  // namespace mog::io
