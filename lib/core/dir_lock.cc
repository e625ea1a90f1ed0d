#include "core/dir_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <utility>

#include "core/check.h"
#include "core/host.h"
#include "core/text.h"

namespace tadell {

namespace fs = std::filesystem;

DirLock::DirLock(DirLock&& other) noexcept { *this = std::move(other); }

DirLock& DirLock::operator=(DirLock&& other) noexcept {
  if (this != &other) {
    Release();
    fd_ = std::exchange(other.fd_, -1);
    file_ = std::move(other.file_);
    exclusive_ = other.exclusive_;
    created_ = other.created_;
    used_ = other.used_;
    previous_ = std::move(other.previous_);
  }
  return *this;
}

DirLock::~DirLock() { Release(); }

DirLock DirLock::Take(const fs::path& file, bool exclusive, const std::string& what) {
  // A releasing process may remove the file between our open and flock: the
  // lock is then on a file nobody else will open, so try again.
  for (int attempt = 0; attempt < 100; ++attempt) {
    bool created = true;
    int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0 && errno == EEXIST) {
      created = false;
      fd = ::open(file.c_str(), O_RDWR | O_CLOEXEC);
      if (fd < 0 && errno == ENOENT) continue;
    }
    if (fd < 0)
      throw std::runtime_error("cannot open the lock file " + file.string() + ": " +
                               std::strerror(errno));
    if (::flock(fd, (exclusive ? LOCK_EX : LOCK_SH) | LOCK_NB) != 0) {
      const int err = errno;
      char buf[512] = {};
      const ssize_t n = ::pread(fd, buf, sizeof(buf) - 1, 0);
      ::close(fd);
      std::string holder = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : "";
      while (!holder.empty() && (holder.back() == '\n' || holder.back() == ' ')) holder.pop_back();
      if (err == EWOULDBLOCK)
        throw InputError(what + " is in use by another tadell run (" +
                         (holder.empty() ? std::string("pid unknown") : Printable(holder)) + ")");
      throw std::runtime_error("cannot lock " + file.string() + ": " + std::strerror(err));
    }
    struct stat held {
    }, now{};
    if (::fstat(fd, &held) != 0 || ::stat(file.c_str(), &now) != 0 || held.st_ino != now.st_ino ||
        held.st_dev != now.st_dev) {
      ::close(fd);
      continue;
    }
    // What a killed process left in the file, put back if this process
    // leaves without using the directory (a refused command changes no byte).
    std::string previous;
    if (!created) {
      char old[512] = {};
      const ssize_t n = ::pread(fd, old, sizeof(old), 0);
      if (n > 0) previous.assign(old, static_cast<std::size_t>(n));
    }
    // Who holds it, for the message of the next process (best effort: a full
    // disk may refuse even these few bytes).
    const std::string holder = "pid " + std::to_string(::getpid()) + " on " + HostName() + "\n";
    if (::ftruncate(fd, 0) == 0 && ::pwrite(fd, holder.data(), holder.size(), 0) < 0) {
      // ignored: the lock is what matters
    }
    DirLock lock;
    lock.fd_ = fd;
    lock.file_ = file;
    lock.exclusive_ = exclusive;
    lock.created_ = created;
    lock.previous_ = std::move(previous);
    return lock;
  }
  throw std::runtime_error("cannot lock " + file.string() + ": it keeps being replaced");
}

void DirLock::Release() {
  if (fd_ < 0) return;
  // Remove the file only while no other process holds it (a shard upgrades
  // its shared lock; if another shard still holds one, the file stays).
  if ((created_ || used_) && (exclusive_ || ::flock(fd_, LOCK_EX | LOCK_NB) == 0)) {
    struct stat held {
    }, now{};
    if (::fstat(fd_, &held) == 0 && ::stat(file_.c_str(), &now) == 0 && held.st_ino == now.st_ino &&
        held.st_dev == now.st_dev)
      ::unlink(file_.c_str());
  } else if (!created_ && !used_ && exclusive_) {
    // Best effort, as the holder's line was.
    if (::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, previous_.data(), previous_.size(), 0) < 0) {
      // ignored: the lock is what matters
    }
  }
  ::close(fd_);
  fd_ = -1;
}

}  // namespace tadell
