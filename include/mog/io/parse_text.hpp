#pragma once
// Parsing command-line values strictly: the whole text must be the number(s).

#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "mog/grasp/grasp.hpp"

namespace mog::io {

/// A finite double, the whole text. Throws InputError(source=flag) naming the text.
double parse_double(std::string_view text, const std::string& flag);

/// A non-negative integer, the whole text (no sign). Throws InputError(source=flag).
std::uint64_t parse_uint(std::string_view text, const std::string& flag);

/// "X,Y,THETA" (m, m, rad), each finite and within the model's sanity bounds.
grasp::Grasp parse_grasp(std::string_view text, const std::string& flag);

/// "A,B,...": exactly one finite number per name, e.g. names {"SXY", "STH"} for
/// "0.001,0.017"; `units` is said in the message ("metres, radians").
std::vector<double> parse_numbers(std::string_view text, const std::string& flag, std::initializer_list<const char*> names,
                                  std::string_view units);

/// "a,b,c": non-empty items, no duplicates.
std::vector<std::string> parse_id_list(std::string_view text, const std::string& flag);

}  // namespace mog::io
