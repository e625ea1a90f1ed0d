// The lock that keeps two processes from writing one directory.
#pragma once

#include <filesystem>
#include <string>

namespace tadell {

// An flock(2) lock on a lock file, held until destruction. On release the
// lock file is removed if this process created it or worked under it
// (`Used()`), and only while no other process holds it: a refused run leaves
// the directory as it found it, a finished one leaves no lock file behind.
class DirLock {
 public:
  DirLock() = default;
  DirLock(DirLock&& other) noexcept;
  DirLock& operator=(DirLock&& other) noexcept;
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;
  ~DirLock();

  // Takes the lock on `file` (created when missing), exclusive or shared,
  // without waiting. When another process holds it, throws InputError
  // "<what> is in use by another tadell run (pid P on HOST)"; other failures
  // (no such directory, a full disk) throw std::runtime_error.
  static DirLock Take(const std::filesystem::path& file, bool exclusive, const std::string& what);

  // This process works in the directory: remove the lock file on release
  // even if an earlier (killed) process left it.
  void Used() { used_ = true; }
  // The lock file was renamed (its directory moved aside) to `file`.
  void Moved(const std::filesystem::path& file) { file_ = file; }
  bool held() const { return fd_ >= 0; }
  void Release();

 private:
  int fd_ = -1;
  std::filesystem::path file_;
  bool exclusive_ = false;
  bool created_ = false;
  bool used_ = false;
  std::string previous_;  // the file's contents before Take wrote its holder line
};

}  // namespace tadell
