#pragma once
// Display colours of objects: a CSS colour name from a fixed table or "#rrggbb".

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace mog::model {

/// An sRGB colour, 8 bits per channel.
struct Rgb {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
  friend bool operator==(Rgb, Rgb) = default;
};

/// Parses "#rrggbb" (either case) or one of the names listed by color_names().
std::optional<Rgb> parse_color(std::string_view text);

/// "#rrggbb", lowercase.
std::string to_hex(Rgb c);

/// The accepted colour names, comma-separated, for error messages.
std::string_view color_names();

/// The colour of objects that name none.
inline constexpr Rgb kDefaultObjectColor{0x9e, 0x9e, 0x9e};

}  // namespace mog::model
