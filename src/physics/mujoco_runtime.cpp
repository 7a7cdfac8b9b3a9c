#include "mujoco_runtime.hpp"

#include <sys/mman.h>
#include <unistd.h>

#include <cstdio>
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

namespace {

// mj_loadXML of `path` (or of the virtual file system's file `path`), errors caught.
ModelPtr load_xml(const char* path, const mjVFS* vfs, std::string& error) {
  char buffer[1024] = "";
  ModelPtr model;
  try {
    model.reset(mj_loadXML(path, vfs, buffer, sizeof buffer));
  } catch (const MujocoError& e) {
    std::snprintf(buffer, sizeof buffer, "%s", e.what());
  }
  if (!model) error = buffer[0] != '\0' ? buffer : "MuJoCo could not compile the model";
  return model;
}

// the text as an in-memory file, read by MuJoCo through its path in /proc; -1 when the
// system offers no such file.
int memory_file(const std::string& text) {
  const int fd = memfd_create("mog_grasp.xml", MFD_CLOEXEC);
  if (fd < 0) return -1;
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = write(fd, text.data() + done, text.size() - done);
    if (n <= 0) {
      close(fd);
      return -1;
    }
    done += static_cast<std::size_t>(n);
  }
  return fd;
}

}  // namespace

ModelPtr load_model(const std::string& mjcf, std::string& error) {
  install_handlers();
  const std::unique_lock<std::shared_mutex> lock(engine_mutex());
  // an in-memory file: MuJoCo's virtual file system is a 2 MB table, cleared three times
  // per compile, which in a fresh process costs as much as the compile itself.
  if (const int fd = memory_file(mjcf); fd >= 0) {
    const std::string path = "/proc/self/fd/" + std::to_string(fd);
    if (access(path.c_str(), R_OK) == 0) {
      ModelPtr model = load_xml(path.c_str(), nullptr, error);
      close(fd);
      return model;
    }
    close(fd);
  }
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
  return load_xml(name, vfs.get(), error);
}

}  // namespace mog::physics::detail
