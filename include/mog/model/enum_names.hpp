#pragma once
// An enum's names as one table, read both ways: the name of a value (to_string) and the
// value of a name (parse_*), so that the two can never disagree.

#include <algorithm>
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace mog::model {

template <class E>
struct EnumName {
  E value;
  std::string_view name;
};

/// The name of `value` in `names`; "unknown" when the table lacks it.
template <class E, std::size_t N>
constexpr std::string_view name_of(const std::array<EnumName<E>, N>& names, E value) {
  for (const EnumName<E>& n : names) {
    if (n.value == value) return n.name;
  }
  return "unknown";
}

/// The value named `text`, or nullopt.
template <class E, std::size_t N>
constexpr std::optional<E> value_of(const std::array<EnumName<E>, N>& names, std::string_view text) {
  for (const EnumName<E>& n : names) {
    if (n.name == text) return n.value;
  }
  return std::nullopt;
}

/// Every name, ", " between them, for messages.
template <class E, std::size_t N>
std::string names_of(const std::array<EnumName<E>, N>& names) {
  std::string all;
  for (const EnumName<E>& n : names) all.append(all.empty() ? "" : ", ").append(n.name);
  return all;
}

}  // namespace mog::model
