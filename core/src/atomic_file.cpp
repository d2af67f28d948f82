#include "pemo/core/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "pemo/core/error.hpp"

namespace pemo {
namespace {

// The fault-injection seam of writeWholeFile(): true when this call is the one to fail.
bool injectedWriteFailure() {
  static const long failAt = [] {
    const char* text = std::getenv("PEMO_TEST_FAIL_WRITE");
    return text ? std::strtol(text, nullptr, 10) : 0L;
  }();
  static std::atomic<long> calls{0};
  return failAt > 0 && ++calls == failAt;
}

[[noreturn]] void writeFailed(const std::string& path, const char* what, int error) {
  throw IoError(path + ": " + what + " (" + std::strerror(error) + ")");
}

}  // namespace

void writeWholeFile(const std::string& path, const std::string& content) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) writeFailed(path, "cannot write", errno);
  int error = injectedWriteFailure() ? ENOSPC : 0;
  for (std::size_t done = 0; error == 0 && done < content.size();) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0)
      error = n < 0 ? errno : ENOSPC;
    else
      done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0 && error == 0) error = errno;  // NFS and quotas report at close
  if (error != 0) {
    ::unlink(path.c_str());
    writeFailed(path, "write failed", error);
  }
}

void writeFileAtomically(const std::string& path, const std::string& content) {
  static std::atomic<unsigned> serial{0};
  const std::string temporary =
      path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(serial++);
  try {
    writeWholeFile(temporary, content);
  } catch (const IoError& e) {
    // The message names the file the caller asked for, not the temporary.
    const std::string reason = e.what();
    throw IoError(path + reason.substr(temporary.size()));
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const int error = errno;
    std::remove(temporary.c_str());
    writeFailed(path, "cannot rename into place", error);
  }
}

std::string readTextFile(const std::string& path, std::size_t maxBytes) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0)
    throw InputError(path + (errno == ENOENT
                                 ? std::string(": no such file")
                                 : ": cannot open (" + std::string(std::strerror(errno)) + ")"));
  if (S_ISDIR(info.st_mode)) throw InputError(path + ": is a folder, not a file");
  if (!S_ISREG(info.st_mode))
    throw InputError(path + ": not a regular file (a device, pipe or socket)");
  if (static_cast<std::size_t>(info.st_size) > maxBytes) {
    const std::string cap = maxBytes % (1u << 20) == 0 ? std::to_string(maxBytes >> 20) + " MiB"
                                                       : std::to_string(maxBytes) + " bytes";
    throw InputError(path + ": " + std::to_string(info.st_size) +
                     " bytes is more than the size limit of " + cap);
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open (" + std::strerror(errno) + ")");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path + ": cannot read");
  return text.str();
}

}  // namespace pemo
