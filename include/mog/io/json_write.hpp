#pragma once
// JSON output that people can read: objects one field per line, short arrays (poses,
// vertices, grasps) on one line.

#include <string>

#include "mog/io/json_read.hpp"

namespace mog::io {

/// Pretty JSON with 2-space indent; arrays whose compact form fits in 100 characters
/// stay on one line. Invalid UTF-8 in strings is replaced, never thrown on.
std::string to_pretty_json(const Json& value);

}  // namespace mog::io
