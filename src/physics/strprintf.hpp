#pragma once
// printf-style formatting into a std::string, for model text and verdict messages.

#include <cstdarg>
#include <cstdio>
#include <string>

namespace mog::physics::detail {

/// The formatted text; longer results than 1023 characters are cut.
__attribute__((format(printf, 1, 2))) inline std::string strprintf(const char* f, ...) {
  char buf[1024];
  va_list ap;
  va_start(ap, f);
  std::vsnprintf(buf, sizeof buf, f, ap);
  va_end(ap);
  return buf;
}

}  // namespace mog::physics::detail
