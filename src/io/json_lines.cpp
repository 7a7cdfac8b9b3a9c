#include "mog/io/json_lines.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <utility>

#include "mog/io/file_io.hpp"
#include "mog/model/input_error.hpp"

namespace mog::io {

namespace {

// results files hold thousands of scenes; far beyond this is not a results file.
constexpr std::size_t kMaxJsonLinesBytes = std::size_t{1} << 30;

std::string read_fd(int fd, const std::string& path) {
  std::string text;
  char buf[1 << 16];
  for (off_t at = 0;;) {
    const ssize_t n = ::pread(fd, buf, sizeof buf, at);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw InputError(path, {}, "cannot read: " + errno_text(errno));
    }
    if (n == 0) return text;
    text.append(buf, static_cast<std::size_t>(n));
    at += n;
    if (text.size() > kMaxJsonLinesBytes) throw InputError(path, {}, "is larger than 1 GiB");
  }
}

JsonLines parse_lines(const std::string& text, const std::string& path) {
  JsonLines out;
  const std::size_t last = text.rfind('\n');
  out.complete_bytes = last == std::string::npos ? 0 : last + 1;
  out.torn_bytes = text.size() - out.complete_bytes;
  std::size_t line = 0;
  for (std::size_t at = 0; at < out.complete_bytes;) {
    const std::size_t end = text.find('\n', at);
    ++line;
    out.values.push_back(parse_json(std::string_view(text).substr(at, end - at), path + " line " + std::to_string(line)));
    at = end + 1;
  }
  return out;
}

void sync_folder_of(const std::string& path) {
  std::filesystem::path dir = std::filesystem::path(path).parent_path();
  if (dir.empty()) dir = ".";
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;  // durability of the entry only; the file itself is written
  (void)::fsync(fd);
  ::close(fd);
}

}  // namespace

JsonLines read_json_lines(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    if (errno == ENOENT) return {};
    throw InputError(path, {}, "cannot open: " + errno_text(errno));
  }
  try {
    JsonLines lines = parse_lines(read_fd(fd, path), path);
    ::close(fd);
    return lines;
  } catch (...) {
    ::close(fd);
    throw;
  }
}

JsonLinesWriter JsonLinesWriter::open(const std::string& path, std::vector<Json>* existing) {
  std::error_code ec;
  const bool existed = std::filesystem::exists(path, ec);
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError(path, {}, "cannot open for appending: " + errno_text(errno));
  JsonLinesWriter writer(path, fd);  // closes fd on every throw below
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    if (errno == EWOULDBLOCK) {
      throw InputError(path, {}, "is being written by another run (it holds the lock); wait for it to end or use another folder");
    }
    throw InputError(path, {}, "cannot lock: " + errno_text(errno));
  }
  if (!existed) sync_folder_of(path);
  JsonLines lines = parse_lines(read_fd(fd, path), path);
  if (lines.torn_bytes > 0) {
    // a write cut short by a kill: not a value, and the next line must not join it.
    if (::ftruncate(fd, static_cast<off_t>(lines.complete_bytes)) != 0 || ::fdatasync(fd) != 0) {
      throw InputError(path, {}, "cannot cut off the torn last line: " + errno_text(errno));
    }
  }
  if (existing != nullptr) *existing = std::move(lines.values);
  return writer;
}

void JsonLinesWriter::append(const Json& value) {
  std::string line = value.dump(-1, ' ', false, Json::error_handler_t::replace);
  line.push_back('\n');
  struct stat st {};
  if (::fstat(fd_, &st) != 0) throw InputError(path_, {}, "cannot append: " + errno_text(errno));
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      // leave no torn line behind for the next append to join.
      (void)::ftruncate(fd_, st.st_size);
      throw InputError(path_, {}, "cannot append: " + errno_text(err));
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fdatasync(fd_) != 0) throw InputError(path_, {}, "cannot append: " + errno_text(errno));
}

JsonLinesWriter::JsonLinesWriter(JsonLinesWriter&& other) noexcept
    : path_(std::move(other.path_)), fd_(std::exchange(other.fd_, -1)) {}

JsonLinesWriter& JsonLinesWriter::operator=(JsonLinesWriter&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    path_ = std::move(other.path_);
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

JsonLinesWriter::~JsonLinesWriter() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock
}

}  // namespace mog::io
