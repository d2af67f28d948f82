#include "child_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>

namespace pemo::app {
namespace {

constexpr std::size_t kMaxOutput = 64u << 10;

// In the child, after fork: only async-signal-safe calls until exec.
[[noreturn]] void execChild(char* const* argv, const char* workDir, int in, int out, int report,
                            pid_t parent) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(127);  // pemo died before prctl took effect
  struct sigaction dflt {};
  dflt.sa_handler = SIG_DFL;
  ::sigaction(SIGINT, &dflt, nullptr);
  ::sigaction(SIGTERM, &dflt, nullptr);
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  int error = 0;
  if (::chdir(workDir) != 0 || ::dup2(in, 0) < 0 || ::dup2(out, 1) < 0 || ::dup2(out, 2) < 0)
    error = errno;
  if (error == 0) {
    ::execvp(argv[0], argv);
    error = errno;
  }
  while (::write(report, &error, sizeof error) < 0 && errno == EINTR) {
  }
  ::_exit(127);
}

void closeFd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

}  // namespace

ChildOutcome runChild(const std::vector<std::string>& argv, const std::string& workDir,
                      const std::string& input, double timeoutSeconds,
                      const std::function<bool()>& stop) {
  ChildOutcome outcome;
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);

  int in[2], out[2], report[2];
  if (::pipe2(in, O_CLOEXEC) != 0) {
    outcome.startErrno = errno;
    outcome.startStep = "pipe";
    return outcome;
  }
  if (::pipe2(out, O_CLOEXEC) != 0 || ::pipe2(report, O_CLOEXEC) != 0) {
    outcome.startErrno = errno;
    outcome.startStep = "pipe";
    ::close(in[0]);
    ::close(in[1]);
    return outcome;
  }
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid == 0) execChild(args.data(), workDir.c_str(), in[0], out[1], report[1], parent);
  const int forkErrno = errno;
  ::close(in[0]);
  ::close(out[1]);
  ::close(report[1]);
  int writeEnd = in[1], readEnd = out[0], reportEnd = report[0];
  if (pid < 0) {
    outcome.startErrno = forkErrno;
    outcome.startStep = "fork";
    closeFd(writeEnd);
    closeFd(readEnd);
    closeFd(reportEnd);
    return outcome;
  }
  // The report pipe closes on a successful exec (CLOEXEC) or carries exec's errno.
  int execErrno = 0;
  ssize_t got;
  while ((got = ::read(reportEnd, &execErrno, sizeof execErrno)) < 0 && errno == EINTR) {
  }
  closeFd(reportEnd);
  if (got == static_cast<ssize_t>(sizeof execErrno)) {
    outcome.startErrno = execErrno;
    outcome.startStep = "exec";
    closeFd(writeEnd);
    closeFd(readEnd);
    ::waitpid(pid, nullptr, 0);
    return outcome;
  }

  // The driver is small (well under a pipe's 64 KiB), so this write does not block on a child
  // that has not started reading yet.
  struct sigaction ignore {
  }, previous{};
  ignore.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &ignore, &previous);  // a child that died early must not kill pemo
  for (std::size_t done = 0; done < input.size();) {
    const ssize_t n = ::write(writeEnd, input.data() + done, input.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  closeFd(writeEnd);
  ::sigaction(SIGPIPE, &previous, nullptr);

  using Clock = std::chrono::steady_clock;
  const auto deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
                         std::isfinite(timeoutSeconds) ? std::max(0.0, timeoutSeconds) : 1e9));
  char buffer[4096];
  while (readEnd >= 0) {
    if (stop && stop()) {
      outcome.stopped = true;
      break;
    }
    if (Clock::now() >= deadline) {
      outcome.timedOut = true;
      break;
    }
    pollfd p{readEnd, POLLIN, 0};
    if (::poll(&p, 1, 100) <= 0) continue;
    const ssize_t n = ::read(readEnd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      closeFd(readEnd);
      break;
    }
    if (outcome.output.size() < kMaxOutput)
      outcome.output.append(buffer, static_cast<std::size_t>(n));
  }
  closeFd(readEnd);
  // A child that closed its output may still run: the same deadline and stop hold until it ends.
  int status = 0;
  for (bool killed = false;;) {
    if (!killed && !outcome.stopped && !outcome.timedOut) {
      if (stop && stop())
        outcome.stopped = true;
      else if (Clock::now() >= deadline)
        outcome.timedOut = true;
    }
    if (!killed && (outcome.stopped || outcome.timedOut)) {
      ::kill(pid, SIGKILL);
      killed = true;
    }
    const pid_t done = ::waitpid(pid, &status, killed ? 0 : WNOHANG);
    if (done == pid || (done < 0 && errno != EINTR)) break;
    if (done == 0) ::usleep(20000);
  }
  if (!outcome.stopped && !outcome.timedOut && WIFEXITED(status)) {
    outcome.exited = true;
    outcome.exitCode = WEXITSTATUS(status);
  }
  return outcome;
}

}  // namespace pemo::app
