#pragma once

#include <functional>
#include <string>

namespace pemo {

/// An exclusive lock on a folder that may not exist yet: flock() on the file `.<name>.lock`
/// beside it (same parent), so two processes writing the same result folder take turns. The
/// kernel drops the lock when its holder dies, however it dies; the lock file itself stays
/// (removing it would let a third process lock a different file of the same name).
class DirLock {
 public:
  /// Blocks until the lock is held. While another process holds it, `whileWaiting` is called
  /// every 50 ms (`first` true the first time, to say so once); it may throw to give up.
  /// @throws pemo::IoError naming the lock file when it cannot be created or locked.
  DirLock(const std::string& dir, const std::function<void(bool first)>& whileWaiting);
  ~DirLock();
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;

  const std::string& lockFile() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace pemo
