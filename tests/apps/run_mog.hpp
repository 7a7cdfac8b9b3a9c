#pragma once
// The mog CLI run in-process, with its exit code and both outputs.

#include <sstream>
#include <string>
#include <vector>

#include "cli.hpp"

namespace mog::test {

struct Outcome {
  int code;
  std::string out;
  std::string err;
};

/// Runs `mog ARGS...` in-process.
inline Outcome mog(std::vector<std::string> args) {
  args.insert(args.begin(), "mog");
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  const int code = cli::run(static_cast<int>(argv.size()), argv.data(), out, err);
  return {code, out.str(), err.str()};
}

}  // namespace mog::test
