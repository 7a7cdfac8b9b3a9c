#pragma once
// The message of the InputError a call throws, for matching in tests.

#include <functional>
#include <string>

#include "mog/model/input_error.hpp"

namespace mog::test {

/// what() of the InputError `f` throws, or "(no error)".
inline std::string input_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace mog::test
