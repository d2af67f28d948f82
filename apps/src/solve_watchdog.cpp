#include "solve_watchdog.hpp"

#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <iostream>
#include <new>

#include "pemo/core/error.hpp"
#include "run_control.hpp"

namespace pemo::app {
namespace {

constexpr int kSolving = 0;
constexpr int kWriting = 1;
constexpr int kCommitting = 2;  // renaming the staged result into place: never interrupted

// The shared record's parts start on cache lines of their own.
constexpr std::size_t lines(std::size_t bytes) {
  return (bytes + 63) / 64 * 64;
}

volatile std::sig_atomic_t forwardTo = 0;

extern "C" void forwardSignal(int signal) {
  if (forwardTo > 0) ::kill(static_cast<pid_t>(forwardTo), signal);
}

void onSignals(void (*handler)(int)) {
  struct sigaction action {};
  action.sa_handler = handler;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

// The child and what it started (gnuplot): its process group, and the child itself should the
// group not have been made.
void signalChild(pid_t child, int signal) {
  ::kill(-child, signal);
  ::kill(child, signal);
}

pid_t waitFor(pid_t child, int& status, int flags) {
  pid_t done;
  do done = ::waitpid(child, &status, flags);
  while (done < 0 && errno == EINTR);
  return done;
}

}  // namespace

// Written by the child only, read by the parent only once the child is dead, except `phase`,
// which the parent polls. Then one StartRecord per start, then its two slots of iterates: two,
// so that a child killed while copying an iterate leaves the previous one whole.
struct SolveWatchdog::Shared {
  std::atomic<int> phase{kSolving};
  std::atomic<int> iterations{0};
};

struct SolveWatchdog::StartRecord {
  std::atomic<int> latest{-1};  // the slot holding the last complete iterate, -1: none
  int size[2] = {0, 0};
  double objective[2] = {0.0, 0.0};
  double violation[2] = {0.0, 0.0};
};

SolveWatchdog::SolveWatchdog(int capacity, int starts)
    : capacity_(std::max(capacity, 0)), starts_(std::max(starts, 1)) {
  static_assert(std::atomic<int>::is_always_lock_free, "shared between processes");
  const auto count = static_cast<std::size_t>(starts_);
  bytes_ = lines(sizeof(Shared)) + count * lines(sizeof(StartRecord)) +
           count * 2 * sizeof(double) * static_cast<std::size_t>(capacity_);
  void* memory = ::mmap(nullptr, bytes_, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (memory == MAP_FAILED) throw std::bad_alloc();
  shared_ = new (memory) Shared;
  for (int k = 0; k < starts_; ++k) new (record(k)) StartRecord;
}

SolveWatchdog::~SolveWatchdog() {
  int status = 0;
  if (child_ > 0) ::waitpid(child_, &status, WNOHANG);  // else init reaps it after pemo
  for (int k = 0; k < starts_; ++k) record(k)->~StartRecord();
  shared_->~Shared();
  ::munmap(shared_, bytes_);
}

SolveWatchdog::StartRecord* SolveWatchdog::record(int start) const {
  char* base = reinterpret_cast<char*>(shared_) + lines(sizeof(Shared));
  return reinterpret_cast<StartRecord*>(base + static_cast<std::size_t>(start) *
                                                   lines(sizeof(StartRecord)));
}

double* SolveWatchdog::slot(int start, int index) const {
  char* base = reinterpret_cast<char*>(shared_) + lines(sizeof(Shared)) +
               static_cast<std::size_t>(starts_) * lines(sizeof(StartRecord));
  return reinterpret_cast<double*>(base) +
         static_cast<std::size_t>(2 * start + index) * static_cast<std::size_t>(capacity_);
}

bool SolveWatchdog::forkSolver(double stopAt, double endAt) {
  std::cout.flush();  // what is buffered would be written twice
  std::cerr.flush();
  std::fflush(nullptr);
  const pid_t parent = ::getpid();
  const int before = interruptSignal();  // the child inherits it: not to be forwarded again
  // Inherited SIG_IGN would reap the child unseen, and its exit status with it.
  std::signal(SIGCHLD, SIG_DFL);
  const pid_t child = ::fork();
  if (child < 0)
    throw Error(ErrorCategory::Internal,
                std::string("cannot start the process that solves within max_wall_time (fork: ") +
                    std::strerror(errno) + "); nothing was written");
  if (child == 0) {
    // Its own process group: a terminal's SIGINT (or a kill of pemo's group) reaches pemo only,
    // which forwards it once; reaching both, the forwarded copy was a second signal to the child,
    // which ends it without writing the interrupted result.
    ::setpgid(0, 0);
    // A background group's writes to a terminal with `stty tostop` would stop it: let them pass.
    std::signal(SIGTTOU, SIG_IGN);
    // A child that outlived a killed parent would write a result nobody waits for.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(1);
    return true;
  }
  ::setpgid(child, child);  // as the child does: whichever runs first
  supervise(child, before, stopAt, endAt);
  return false;
}

void SolveWatchdog::supervise(pid_t child, int before, double stopAt, double endAt) {
  forwardTo = child;
  onSignals(forwardSignal);
  // A signal between fork() and the handler above only set the flag.
  if (const int signal = interruptSignal(); signal != before) ::kill(child, signal);
  int status = 0;
  pid_t waited = 0;
  for (;;) {
    waited = waitFor(child, status, WNOHANG);
    if (waited == child || waited < 0) break;
    const double now = runElapsed();
    const int phase = shared_->phase.load();
    if (phase != kCommitting && ((phase == kSolving && now >= stopAt) || now >= endAt)) {
      // Stopped, the child can no longer touch the shared iterate; killed, it frees its memory
      // while the parent writes, which waiting for its end would not overlap (a large model's
      // teardown took 0.12 s).
      signalChild(child, SIGSTOP);
      waited = waitFor(child, status, WUNTRACED);
      if (waited == child && !WIFSTOPPED(status)) break;  // it ended by itself meanwhile
      const int stoppedIn = shared_->phase.load();
      const bool solving = stoppedIn == kSolving;
      // It began to write just now, or to rename the result into place (killed there, it could
      // leave the folder changed although pemo says it is not): let it.
      if ((!solving && now < endAt) || stoppedIn == kCommitting) {
        signalChild(child, SIGCONT);
        continue;
      }
      signalChild(child, SIGKILL);
      child_ = child;
      outcome_ = solving ? Outcome::Stopped : Outcome::WriteLate;
      break;
    }
    const timespec pause{0, 2'000'000};  // 2 ms: a small part of the slack the limit allows
    ::nanosleep(&pause, nullptr);
  }
  forwardTo = 0;
  installInterruptHandlers();
  if (outcome_ != Outcome::Finished) return;
  if (waited < 0) {  // the child was lost (cannot happen with SIGCHLD at its default)
    exitStatus_ = 3;
    return;
  }
  if (WIFSIGNALED(status)) {  // end as the child ended (a second SIGINT, SIGKILL, a crash)
    std::signal(WTERMSIG(status), SIG_DFL);
    std::raise(WTERMSIG(status));
    exitStatus_ = 128 + WTERMSIG(status);
    return;
  }
  exitStatus_ = WIFEXITED(status) ? WEXITSTATUS(status) : 3;
}

void SolveWatchdog::record(const solvers::IterationInfo& info) {
  if (!info.x || info.x->size() > capacity_ || info.start < 0 || info.start >= starts_) return;
  const Eigen::VectorXd& x = *info.x;
  std::lock_guard<std::mutex> lock(recording_);
  StartRecord& start = *record(info.start);
  const int next = start.latest.load() == 0 ? 1 : 0;
  std::copy(x.data(), x.data() + x.size(), slot(info.start, next));
  start.size[next] = static_cast<int>(x.size());
  start.objective[next] = info.objective;
  start.violation[next] = info.maxViolation;
  start.latest.store(next);
  if (info.iteration > 0) shared_->iterations.fetch_add(1);
}

void SolveWatchdog::markWriting() {
  shared_->phase.store(kWriting);
}

void SolveWatchdog::markCommitting(bool committing) {
  shared_->phase.store(committing ? kCommitting : kWriting);
}

SolveWatchdog::Iterate SolveWatchdog::bestIterate(double tolerance) const {
  int best = -1;
  const auto better = [&](const StartRecord& a, const StartRecord& b) {
    const double va = a.violation[a.latest], vb = b.violation[b.latest];
    if ((va <= tolerance) != (vb <= tolerance)) return va <= tolerance;
    return va <= tolerance ? a.objective[a.latest] < b.objective[b.latest] : va < vb;
  };
  for (int k = 0; k < starts_; ++k)
    if (record(k)->latest.load() >= 0 && (best < 0 || better(*record(k), *record(best)))) best = k;
  if (best < 0) return {};
  const StartRecord& chosen = *record(best);
  const int latest = chosen.latest.load();
  return {Eigen::Map<const Eigen::VectorXd>(slot(best, latest), chosen.size[latest]), best};
}

int SolveWatchdog::iterations() const {
  return shared_->iterations.load();
}

}  // namespace pemo::app
