#include "run_command.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace pemo::test {
namespace {

std::string quote(const std::string& arg) {
  std::string quoted = "'";
  for (const char c : arg) quoted += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

CommandResult runPemo(const std::vector<std::string>& args, const std::string& workDir,
                      const std::string& shellPrefix) {
  return runCommand(PEMO_EXECUTABLE, args, workDir, shellPrefix);
}

CommandResult runCommand(const std::string& program, const std::vector<std::string>& args,
                         const std::string& workDir, const std::string& shellPrefix) {
  static std::atomic<int> counter{0};
  const auto base = std::filesystem::temp_directory_path() /
                    ("pemo_cli_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  std::string command;
  if (!workDir.empty()) command += "cd " + quote(workDir) + " && ";
  command += shellPrefix + quote(program);
  for (const auto& arg : args) command += " " + quote(arg);
  command +=
      " >" + quote(base.string() + ".out") + " 2>" + quote(base.string() + ".err") + " </dev/null";
  const int raw = std::system(command.c_str());
  CommandResult result;
  result.exitStatus = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  result.out = slurp(base.string() + ".out");
  result.err = slurp(base.string() + ".err");
  std::filesystem::remove(base.string() + ".out");
  std::filesystem::remove(base.string() + ".err");
  return result;
}

int lineCount(const std::string& text) {
  int lines = 0;
  for (const char c : text) lines += (c == '\n');
  if (!text.empty() && text.back() != '\n') ++lines;
  return lines;
}

}  // namespace pemo::test
