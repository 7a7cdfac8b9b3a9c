#pragma once
// The mog command-line tool as a function, so tests can run it in-process.

#include <iosfwd>

namespace mog::cli {

/// Exit codes: 0 success, 1 an internal error (a bug: please report), 2 bad input or
/// bad flags (the message names the file, field and value), 3 the system lacks what the
/// command needs (no OpenGL context for the camera: the message says what is missing).
inline constexpr int kExitOk = 0;
inline constexpr int kExitInternal = 1;
inline constexpr int kExitInput = 2;
inline constexpr int kExitUnavailable = 3;

/// Runs `mog` with the given arguments (argv[0] is the program name). Results go to
/// `out` as JSON; errors and help to `err` (help to `out`).
int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace mog::cli
