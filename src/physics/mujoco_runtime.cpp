#include "mujoco_runtime.hpp"

#include <cstring>
#include <mutex>

namespace mog::physics::detail {

namespace {

void on_warning(const char* message) {
  WarningLog& log = thread_warnings();
  ++log.count;
  log.last = message;
}

// mju_error must not return (MuJoCo would carry on with a broken state); unwinding out of
// the engine to the simulation's catch is what the engine's C++ build supports.
void on_error(const char* message) { throw MujocoError(message); }

}  // namespace

std::shared_mutex& engine_mutex() {
  static std::shared_mutex m;
  return m;
}

WarningLog& thread_warnings() {
  thread_local WarningLog log;
  return log;
}

void install_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_warning = on_warning;
    mju_user_error = on_error;
  });
}

ModelPtr load_model(const std::string& mjcf, std::string& error) {
  install_handlers();
  const std::unique_lock<std::shared_mutex> lock(engine_mutex());
  auto vfs = std::make_unique<mjVFS>();  // about 2 MB: never on the stack
  mj_defaultVFS(vfs.get());
  // the files are freed on every way out.
  struct VfsGuard {
    mjVFS* vfs;
    ~VfsGuard() { mj_deleteVFS(vfs); }
  } guard{vfs.get()};
  const char* name = "mog_grasp.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(mjcf.size())) != 0) {
    error = "the model does not fit MuJoCo's virtual file system";
    return nullptr;
  }
  const int index = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[index], mjcf.data(), mjcf.size());
  char buffer[1024] = "";
  ModelPtr model;
  try {
    model.reset(mj_loadXML(name, vfs.get(), buffer, sizeof buffer));
  } catch (const MujocoError& e) {
    std::snprintf(buffer, sizeof buffer, "%s", e.what());
  }
  if (!model) error = buffer[0] != '\0' ? buffer : "MuJoCo could not compile the model";
  return model;
}

}  // namespace mog::physics::detail
