#include "run_control.hpp"

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <thread>

namespace pemo::app {
namespace {

volatile std::sig_atomic_t received = 0;
// Set while the program starts, before main().
const std::chrono::steady_clock::time_point runStart = std::chrono::steady_clock::now();

std::string& currentActivity() {
  static std::string text = "starting";
  return text;
}

extern "C" void onInterrupt(int signal) {
  if (received != 0) {  // the second signal: stop now
    std::signal(signal, SIG_DFL);
    std::raise(signal);
    return;
  }
  received = signal;
}

}  // namespace

void installInterruptHandlers() {
  struct sigaction action {};
  action.sa_handler = onInterrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // system calls resume; every wait polls the flag instead
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

int interruptSignal() {
  return received;
}

std::string signalName(int signal) {
  return signal == SIGINT    ? "SIGINT"
         : signal == SIGTERM ? "SIGTERM"
                             : "signal " + std::to_string(signal);
}

void testSignalAt(const char* phase) {
  const char* at = std::getenv("PEMO_TEST_SIGNAL_AT");
  if (at && std::strcmp(at, phase) == 0 && received == 0) std::raise(SIGTERM);
}

void testStallAt(int iteration) {
  static const char* at = std::getenv("PEMO_TEST_STALL_AT");
  if (!at || std::atoi(at) != iteration) return;
  for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
}

void testCommitDelay() {
  if (const char* seconds = std::getenv("PEMO_TEST_COMMIT_DELAY"))
    std::this_thread::sleep_for(std::chrono::duration<double>(std::atof(seconds)));
}

void setActivity(std::string what) {
  currentActivity() = std::move(what);
}

const std::string& activity() {
  return currentActivity();
}

double runElapsed() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - runStart).count();
}

void throwIfInterrupted(const std::string& dir) {
  if (const int signal = interruptSignal())
    throw InterruptedWrite("interrupted by " + signalName(signal) + " while writing " + dir +
                           "; the previous result there is unchanged");
}

}  // namespace pemo::app
