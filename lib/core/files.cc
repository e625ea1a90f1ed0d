#include "core/files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "core/check.h"

namespace tadell {

namespace fs = std::filesystem;

namespace {

// Writes all of `content` to `fd`; false with errno set on failure.
bool WriteAll(int fd, std::string_view content) {
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  return true;
}

// Opens `path` with `flags`, writes `content`, fsyncs and closes it; on
// failure returns the step and the cause ("write: No space left on device")
// and has closed the file.
std::string WriteAndClose(const fs::path& path, int flags, std::string_view content) {
  const int fd = ::open(path.c_str(), flags | O_WRONLY | O_CLOEXEC, 0644);
  if (fd < 0) return std::string("open: ") + std::strerror(errno);
  const char* step = nullptr;
  if (!WriteAll(fd, content))
    step = "write";
  else if (::fsync(fd) != 0)
    step = "fsync";
  if (step) {
    const int err = errno;  // close may overwrite it
    ::close(fd);
    return std::string(step) + ": " + std::strerror(err);
  }
  // close reports deferred write errors (NFS, a full disk).
  if (::close(fd) != 0) return std::string("close: ") + std::strerror(errno);
  return "";
}

}  // namespace

void WriteFileAtomic(const fs::path& path, std::string_view content) {
  const fs::path tmp = path.string() + ".tmp." + std::to_string(::getpid());
  std::string error = WriteAndClose(tmp, O_CREAT | O_TRUNC, content);
  if (error.empty() && ::rename(tmp.c_str(), path.c_str()) != 0)
    error = std::string("rename: ") + std::strerror(errno);
  if (error.empty()) return;
  ::unlink(tmp.c_str());
  throw std::runtime_error("cannot write " + path.string() + ": " + error);
}

void WriteStatusFile(const fs::path& path, std::string_view content) {
  try {
    WriteFileAtomic(path, content);
  } catch (const std::runtime_error& atomic) {
    // Only a status that exists needs replacing (a new, possibly empty,
    // file would be worse than none).
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) throw;
    const std::string error = WriteAndClose(path, O_TRUNC, content);
    if (error.empty()) return;
    throw std::runtime_error(std::string(atomic.what()) + "; in place too: " + error);
  }
}

std::string ReadFile(const fs::path& path) {
  auto fail = [&](int err) {
    throw InputError("cannot read " + path.string() + ": " + std::strerror(err));
  };
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail(errno);
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) {
    ::close(fd);
    fail(EISDIR);
  }
  std::string content;
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof(buf));
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      fail(err);
    }
    content.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return content;
}

}  // namespace tadell
