#include "pemo/core/dir_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <thread>

#include "pemo/core/error.hpp"

namespace pemo {

DirLock::DirLock(const std::string& dir, const std::function<void(bool first)>& whileWaiting) {
  const std::filesystem::path folder = std::filesystem::path(dir).lexically_normal();
  const auto name = folder.filename().empty() ? folder.parent_path().filename() : folder.filename();
  const auto parent =
      folder.filename().empty() ? folder.parent_path().parent_path() : folder.parent_path();
  path_ = ((parent.empty() ? std::filesystem::path(".") : parent) / ("." + name.string() + ".lock"))
              .string();
  fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw IoError(path_ + ": cannot create the lock file (" + std::strerror(errno) + ")");
  bool waited = false;
  while (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    if (error != EWOULDBLOCK && error != EINTR) {
      ::close(fd_);
      throw IoError(path_ + ": cannot lock (" + std::strerror(error) + ")");
    }
    if (whileWaiting) {
      try {
        whileWaiting(!waited);
      } catch (...) {
        ::close(fd_);
        throw;
      }
    }
    waited = true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

DirLock::~DirLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the last descriptor releases the flock
}

}  // namespace pemo
