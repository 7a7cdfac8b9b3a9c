#pragma once
// Parsing command-line values strictly: the whole text must be the number(s).

#include <cstdint>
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

/// "a,b,c": non-empty items, no duplicates.
std::vector<std::string> parse_id_list(std::string_view text, const std::string& flag);

}  // namespace mog::io
