#include "mog/io/file_io.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <vector>

#include "mog/model/input_error.hpp"

namespace mog::io {

// strerror_r, GNU flavour: thread-safe, returns the message.
std::string errno_text(int err) {
  char buf[256];
  return ::strerror_r(err, buf, sizeof buf);
}

namespace {

// reads all of fd, failing past the size limit.
std::string read_all(int fd, const std::string& name) {
  std::string out;
  std::vector<char> buf(1 << 16);
  for (;;) {
    const ssize_t n = ::read(fd, buf.data(), buf.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      throw InputError(name, {}, "cannot read: " + errno_text(errno));
    }
    if (n == 0) break;
    out.append(buf.data(), static_cast<std::size_t>(n));
    if (out.size() > kMaxInputBytes) {
      throw InputError(name, {}, "is larger than " + std::to_string(kMaxInputBytes >> 20) + " MiB");
    }
  }
  return out;
}

}  // namespace

std::string read_text_file(const std::string& path) {
  if (path == "-") return read_all(STDIN_FILENO, "<stdin>");
  if (path.empty()) throw InputError("(file name)", {}, "is empty");
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw InputError(path, {}, "cannot open: " + errno_text(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0 || S_ISDIR(st.st_mode)) {
    ::close(fd);
    throw InputError(path, {}, "is a directory, not a file");
  }
  try {
    std::string text = read_all(fd, path);
    ::close(fd);
    return text;
  } catch (...) {
    ::close(fd);
    throw;
  }
}

void ensure_writable_file(const std::string& path) {
  if (path.empty()) throw InputError("(output file name)", {}, "is empty");
  namespace fs = std::filesystem;
  const fs::path target(path);
  fs::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (fs::is_directory(target, ec)) throw InputError(path, {}, "cannot write: it is a directory");
  if (!fs::is_directory(dir, ec)) throw InputError(path, {}, "cannot write: folder " + dir.string() + " does not exist");
  if (::access(dir.c_str(), W_OK | X_OK) != 0) throw InputError(path, {}, "cannot write: " + errno_text(errno));
}

void write_file_atomic(const std::string& path, std::string_view content) {
  ensure_writable_file(path);
  namespace fs = std::filesystem;
  const fs::path target(path);
  fs::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  std::string base(".");
  base.append(target.filename().string()).append(".tmp.XXXXXX");
  const std::string tmpl = (dir / base).string();
  std::vector<char> name(tmpl.begin(), tmpl.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0) throw InputError(path, {}, "cannot write: " + errno_text(errno));
  const std::string tmp(name.data());
  const auto fail = [&](int err) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw InputError(path, {}, "cannot write: " + errno_text(err));
  };
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(errno);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fchmod(fd, 0644) != 0 || ::fsync(fd) != 0) fail(errno);
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw InputError(path, {}, "cannot write: " + errno_text(err));
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw InputError(path, {}, "cannot write: " + errno_text(err));
  }
}

void ensure_writable_directory(const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty()) throw InputError("(output folder)", {}, "is empty");
  std::error_code ec;
  if (fs::exists(path, ec) && !fs::is_directory(path, ec)) {
    throw InputError(path, {}, "cannot write: exists and is not a folder");
  }
  fs::create_directories(path, ec);
  if (ec) throw InputError(path, {}, "cannot create folder: " + ec.message());
  if (::access(path.c_str(), W_OK | X_OK) != 0) throw InputError(path, {}, "cannot write: " + errno_text(errno));
}

}  // namespace mog::io
