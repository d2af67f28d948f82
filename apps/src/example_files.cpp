#include "example_files.hpp"

#include <filesystem>

namespace pemo::app {

std::optional<std::string> findExampleDir(const std::string& name) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    const auto installed = exe.parent_path().parent_path() / "share" / "pemo" / "examples" / name;
    if (fs::is_directory(installed, error)) return installed.lexically_normal().string();
  }
#ifdef PEMO_SOURCE_EXAMPLES_DIR
  const auto source = fs::path(PEMO_SOURCE_EXAMPLES_DIR) / name;
  if (fs::is_directory(source, error)) return source.string();
#endif
  return std::nullopt;
}

}  // namespace pemo::app
