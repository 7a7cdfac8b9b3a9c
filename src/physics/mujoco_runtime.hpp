#pragma once
// MuJoCo's process-wide hooks and loading, wrapped: the only place that deals with
// MuJoCo's global state (its error and warning callbacks and its XML parser).

#include <mujoco/mujoco.h>

#include <memory>
#include <shared_mutex>
#include <stdexcept>
#include <string>

namespace mog::physics::detail {

/// Thrown by MuJoCo's error callback (mju_error), so a fatal MuJoCo error unwinds to
/// the simulation that caused it instead of aborting the process.
class MujocoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Installs the error and warning handlers once per process (idempotent, thread-safe).
void install_handlers();

/// Warnings MuJoCo reported on this thread since the last reset, and the last message.
struct WarningLog {
  int count = 0;
  std::string last;
};
WarningLog& thread_warnings();

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

/// Compiling a model may swap MuJoCo's global error handlers for its own while it runs;
/// simulations hold this lock shared and compiles hold it exclusively, so no simulation
/// ever runs under the compiler's handlers.
std::shared_mutex& engine_mutex();

/// Compiles MJCF text held in memory (an in-memory file, or MuJoCo's virtual file system
/// where the system has none). Calls are serialised: MuJoCo 2.2's parser keeps global
/// state. On failure returns null and sets `error`.
ModelPtr load_model(const std::string& mjcf, std::string& error);

}  // namespace mog::physics::detail
