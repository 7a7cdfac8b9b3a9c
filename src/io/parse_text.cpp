#include "mog/io/parse_text.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "mog/model/input_error.hpp"
#include "mog/model/limits.hpp"

namespace mog::io {

namespace {

std::vector<std::string_view> split(std::string_view text, char sep) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  for (;;) {
    const std::size_t p = text.find(sep, start);
    parts.push_back(text.substr(start, p == std::string_view::npos ? std::string_view::npos : p - start));
    if (p == std::string_view::npos) break;
    start = p + 1;
  }
  return parts;
}

std::string quoted(std::string_view s) {
  std::string q(s.substr(0, 80));
  return "\"" + q + (s.size() > 80 ? "..." : "") + "\"";
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

}  // namespace

double parse_double(std::string_view text, const std::string& flag) {
  const std::string_view t = trim(text);
  double v = 0.0;
  const char* begin = t.data();
  const char* end = t.data() + t.size();
  if (!t.empty() && *begin == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, v);
  if (t.empty() || ec != std::errc() || ptr != end || !std::isfinite(v)) {
    throw InputError(flag, {}, "expected a finite number, got " + quoted(text));
  }
  return v;
}

std::uint64_t parse_uint(std::string_view text, const std::string& flag) {
  const std::string_view t = trim(text);
  std::uint64_t v = 0;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || ec != std::errc() || ptr != t.data() + t.size()) {
    throw InputError(flag, {}, "expected a non-negative integer below 2^64, got " + quoted(text));
  }
  return v;
}

grasp::Grasp parse_grasp(std::string_view text, const std::string& flag) {
  const std::vector<std::string_view> parts = split(text, ',');
  if (parts.size() != 3) {
    throw InputError(flag, {},
                     "expected X,Y,THETA (metres, metres, radians), got " + std::to_string(parts.size()) +
                         " value(s) in " + quoted(text));
  }
  const char* names[3] = {"X", "Y", "THETA"};
  double v[3] = {};
  for (std::size_t i = 0; i < 3; ++i) {
    try {
      v[i] = parse_double(parts[i], flag);
    } catch (const InputError&) {
      throw InputError(flag, {}, std::string(names[i]) + " must be a finite number, got " + quoted(parts[i]) +
                                     " in " + quoted(text));
    }
    const double bound = i < 2 ? model::kMaxAbsCoordinate : model::kMaxAbsAngle;
    if (std::abs(v[i]) > bound) {
      std::ostringstream os;
      os << names[i] << " must have magnitude at most " << bound << (i < 2 ? " m" : " rad") << ", got "
         << quoted(parts[i]);
      throw InputError(flag, {}, os.str());
    }
  }
  return {v[0], v[1], v[2]};
}

std::vector<double> parse_numbers(std::string_view text, const std::string& flag, std::initializer_list<const char*> names,
                                  std::string_view units) {
  const std::vector<std::string_view> parts = split(text, ',');
  std::string pattern;
  for (const char* n : names) {
    if (!pattern.empty()) pattern += ',';
    pattern += n;
  }
  if (parts.size() != names.size()) {
    throw InputError(flag, {},
                     "expected " + pattern + " (" + std::string(units) + "), got " + std::to_string(parts.size()) +
                         " value(s) in " + quoted(text));
  }
  std::vector<double> v;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    try {
      v.push_back(parse_double(parts[i], flag));
    } catch (const InputError&) {
      std::string message = names.begin()[i];
      message += " must be a finite number, got " + quoted(parts[i]) + " in " + quoted(text);
      throw InputError(flag, {}, message);
    }
  }
  return v;
}

std::vector<std::string> parse_id_list(std::string_view text, const std::string& flag) {
  std::vector<std::string> ids;
  for (const std::string_view part : split(text, ',')) {
    const std::string_view id = trim(part);
    if (id.empty()) throw InputError(flag, {}, "empty id in " + quoted(text));
    if (std::find(ids.begin(), ids.end(), id) != ids.end()) {
      throw InputError(flag, {}, "id " + quoted(id) + " is listed twice");
    }
    ids.emplace_back(id);
  }
  return ids;
}

}  // namespace mog::io
