#include "mog/model/color.hpp"

#include <array>
#include <cstdio>
#include <utility>

namespace mog::model {

namespace {

// muted versions of the named colours, readable with black labels on top.
constexpr std::array<std::pair<std::string_view, Rgb>, 14> kNamed{{
    {"red", {0xe0, 0x4b, 0x4b}},     {"green", {0x4c, 0xaf, 0x50}},  {"blue", {0x42, 0x7e, 0xdb}},
    {"yellow", {0xf2, 0xd1, 0x3a}},  {"orange", {0xf3, 0x92, 0x2e}}, {"pink", {0xf0, 0x8c, 0xc0}},
    {"purple", {0x8e, 0x5c, 0xc7}},  {"cyan", {0x3c, 0xc4, 0xd4}},   {"brown", {0x9a, 0x6b, 0x45}},
    {"grey", {0x9e, 0x9e, 0x9e}},    {"gray", {0x9e, 0x9e, 0x9e}},   {"black", {0x30, 0x30, 0x30}},
    {"white", {0xf5, 0xf5, 0xf5}},   {"magenta", {0xd0, 0x4c, 0xd0}},
}};

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

std::optional<Rgb> parse_color(std::string_view text) {
  if (text.size() == 7 && text[0] == '#') {
    std::array<int, 6> d{};
    for (std::size_t i = 0; i < 6; ++i) {
      d[i] = hex_digit(text[i + 1]);
      if (d[i] < 0) return std::nullopt;
    }
    return Rgb{static_cast<std::uint8_t>(d[0] * 16 + d[1]), static_cast<std::uint8_t>(d[2] * 16 + d[3]),
               static_cast<std::uint8_t>(d[4] * 16 + d[5])};
  }
  for (const auto& [name, rgb] : kNamed) {
    if (name == text) return rgb;
  }
  return std::nullopt;
}

std::string to_hex(Rgb c) {
  std::array<char, 8> buf{};
  std::snprintf(buf.data(), buf.size(), "#%02x%02x%02x", c.r, c.g, c.b);
  return {buf.data(), 7};
}

std::string_view color_names() {
  return "red, green, blue, yellow, orange, pink, purple, cyan, brown, grey, gray, black, white, "
         "magenta, or #rrggbb";
}

}  // namespace mog::model
