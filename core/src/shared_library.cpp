#include "pemo/core/shared_library.hpp"

#include <dlfcn.h>
#include <sys/stat.h>

#include "pemo/core/error.hpp"

namespace pemo {
namespace {

std::string lastDlError() {
  const char* text = dlerror();
  return text ? text : "unknown dynamic loader error";
}

}  // namespace

SharedLibrary::SharedLibrary(const std::string& path) : path_(path) {
  // dlopen searches LD_LIBRARY_PATH for a name without '/', which would load some other file
  // than the one named; and its text for a missing file is less plain than ours.
  struct stat info {};
  if (stat(path.c_str(), &info) != 0) throw PluginError(path + ": no such file");
  if (!S_ISREG(info.st_mode)) throw PluginError(path + ": not a regular file");
  const std::string openPath = path.find('/') == std::string::npos ? "./" + path : path;
  dlerror();
  handle_ = dlopen(openPath.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle_) throw PluginError(path + ": cannot load: " + lastDlError());
}

SharedLibrary::~SharedLibrary() {
  if (handle_) dlclose(handle_);
}

void* SharedLibrary::find(const std::string& name) const noexcept {
  dlerror();
  return dlsym(handle_, name.c_str());
}

void* SharedLibrary::symbol(const std::string& name) const {
  dlerror();
  void* address = dlsym(handle_, name.c_str());
  if (!address) {
    const char* text = dlerror();
    throw PluginError(path_ + ": no symbol '" + name + "'" +
                      (text ? std::string(" (") + text + ")" : std::string()));
  }
  return address;
}

}  // namespace pemo
