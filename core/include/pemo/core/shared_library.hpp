#pragma once

#include <string>

namespace pemo {

/// A shared object opened with dlopen(RTLD_NOW | RTLD_LOCAL) and closed when this is destroyed.
///
/// RTLD_NOW makes unresolved symbols fail at open, with the loader's message, instead of at the
/// first call deep inside a solve; RTLD_LOCAL keeps one plugin's symbols from satisfying
/// another's. Whoever holds objects created by the library must keep this alive longer
/// (share ownership of it), because closing it unmaps their code.
class SharedLibrary {
 public:
  /// Opens @p path; throws pemo::PluginError "<path>: <reason>" (file missing, not a shared
  /// object, unresolved symbols: the dynamic loader's text).
  explicit SharedLibrary(const std::string& path);
  ~SharedLibrary();
  SharedLibrary(const SharedLibrary&) = delete;
  SharedLibrary& operator=(const SharedLibrary&) = delete;

  /// Address of symbol @p name, or nullptr if the library does not define it.
  void* find(const std::string& name) const noexcept;
  /// Address of symbol @p name; throws pemo::PluginError "<path>: no symbol '<name>' (...)".
  void* symbol(const std::string& name) const;

  const std::string& path() const { return path_; }

 private:
  std::string path_;
  void* handle_ = nullptr;
};

}  // namespace pemo
