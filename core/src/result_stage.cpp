#include "pemo/core/result_stage.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>

#include "pemo/core/atomic_file.hpp"
#include "pemo/core/error.hpp"

namespace pemo {
namespace {

namespace fs = std::filesystem;

constexpr const char* kManifestHeader = "pemo-result 1";

[[noreturn]] void ioFailure(const std::string& what, int error) {
  throw IoError(what + " (" + std::strerror(error) + ")");
}

std::string topLevel(const std::string& relative) {
  return relative.substr(0, relative.find('/'));
}

}  // namespace

std::string newRunId() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%SZ", &utc);
  std::random_device random;
  char id[80];
  std::snprintf(id, sizeof id, "%s-%ld-%08x", stamp, static_cast<long>(::getpid()),
                static_cast<unsigned>(random()));
  return id;
}

std::vector<std::pair<std::uintmax_t, std::string>> readResultManifest(const std::string& dir,
                                                                       std::string* runId) {
  std::vector<std::pair<std::uintmax_t, std::string>> files;
  std::ifstream in(fs::path(dir) / ResultStage::kManifest);
  std::string line;
  if (!std::getline(in, line) || line != kManifestHeader) return files;
  while (std::getline(in, line)) {
    if (line.rfind("run_id ", 0) == 0) {
      if (runId) *runId = line.substr(7);
      continue;
    }
    const auto space = line.find(' ');
    if (space == std::string::npos || space == 0) continue;
    files.emplace_back(std::strtoull(line.c_str(), nullptr, 10), line.substr(space + 1));
  }
  return files;
}

void replaceResultFile(const std::string& dir, const std::string& relative,
                       const std::string& content,
                       const std::function<void(bool first)>& whileWaiting) {
  const DirLock lock(dir, whileWaiting);
  std::string runId;
  auto files = readResultManifest(dir, &runId);
  const std::string file = (fs::path(dir) / relative).string();
  writeFileAtomically(file, content);
  if (files.empty()) return;
  const auto entry =
      std::find_if(files.begin(), files.end(), [&](const auto& f) { return f.second == relative; });
  if (entry == files.end())
    files.emplace_back(content.size(), relative);
  else
    entry->first = content.size();
  std::ostringstream manifest;
  manifest << kManifestHeader << "\nrun_id " << runId << "\n";
  for (const auto& [bytes, name] : files) manifest << bytes << ' ' << name << "\n";
  writeFileAtomically((fs::path(dir) / ResultStage::kManifest).string(), manifest.str());
}

ResultStage::ResultStage(const std::string& dir, std::string runId,
                         const std::function<void(bool first)>& whileWaiting)
    : runId_(std::move(runId)) {
  std::error_code ec;
  fs::path folder = fs::path(dir).lexically_normal();
  if (folder.filename().empty()) folder = folder.parent_path();
  if (fs::is_symlink(folder, ec)) folder = fs::canonical(folder, ec);
  folder = fs::absolute(folder, ec);
  dir_ = folder.string();
  parent_ = folder.parent_path().string();
  name_ = folder.filename().string();
  fs::create_directories(parent_, ec);
  if (ec)
    throw IoError(parent_ + ": cannot create the output folder's parent (" + ec.message() + ")");
  if (fs::exists(folder, ec) && !fs::is_directory(folder, ec))
    throw IoError(dir_ + ": exists and is not a folder; cannot write a result there");
  lock_ = std::make_unique<DirLock>(dir_, whileWaiting);
  // Under the lock no other writer stages into this folder: whatever staging or swapped-out
  // folder is left was a killed writer's.
  const std::string prefix = "." + name_ + ".stage-";
  for (const auto& entry : fs::directory_iterator(parent_, ec))
    if (entry.path().filename().string().rfind(prefix, 0) == 0) fs::remove_all(entry.path(), ec);
  stage_ = (fs::path(parent_) / (prefix + runId_)).string();
  if (::mkdir(stage_.c_str(), 0755) != 0)
    ioFailure(stage_ + ": cannot create the staging folder beside " + dir_, errno);
}

ResultStage::~ResultStage() {
  if (committed_) return;
  std::error_code ignored;
  fs::remove_all(stage_, ignored);
}

std::string ResultStage::path(const std::string& relative) const {
  return (fs::path(stage_) / relative).string();
}

void ResultStage::createFolder(const std::string& relative) {
  if (::mkdir(path(relative).c_str(), 0755) != 0 && errno != EEXIST)
    ioFailure(dir_ + "/" + relative + ": cannot create the folder", errno);
}

void ResultStage::write(const std::string& relative, const std::string& content) {
  try {
    writeWholeFile(path(relative), content);
  } catch (const IoError& e) {
    // Name the file the user will look for, not its staging copy.
    throw IoError(dir_ + "/" + relative + std::string(e.what()).substr(path(relative).size()));
  }
  files_.emplace_back(content.size(), relative);
}

void ResultStage::adopt(const std::string& relative) {
  std::error_code ec;
  const auto bytes = fs::file_size(path(relative), ec);
  if (ec)
    throw IoError(dir_ + "/" + relative + ": missing after it was written (" + ec.message() + ")");
  files_.emplace_back(bytes, relative);
}

void ResultStage::carryForeignEntries(std::vector<std::string>& carried) const {
  std::set<std::string> ours{kManifest};
  for (const auto& file : readResultManifest(dir_)) ours.insert(topLevel(file.second));
  for (const auto& file : files_) ours.insert(topLevel(file.second));
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir_, ec)) {
    const std::string name = entry.path().filename().string();
    if (ours.count(name)) continue;
    if (std::rename(entry.path().c_str(), path(name).c_str()) == 0) carried.push_back(name);
  }
}

void ResultStage::commit() {
  std::ostringstream manifest;
  manifest << kManifestHeader << "\nrun_id " << runId_ << "\n";
  for (const auto& [bytes, relative] : files_) manifest << bytes << ' ' << relative << "\n";
  write(kManifest, manifest.str());

  std::error_code ec;
  if (!fs::exists(dir_, ec)) {
    if (std::rename(stage_.c_str(), dir_.c_str()) != 0)
      ioFailure(dir_ + ": cannot put the result in place", errno);
    committed_ = true;
    return;
  }
  std::vector<std::string> carried;
  carryForeignEntries(carried);
  if (::renameat2(AT_FDCWD, stage_.c_str(), AT_FDCWD, dir_.c_str(), RENAME_EXCHANGE) == 0) {
    committed_ = true;
    fs::remove_all(stage_, ec);  // now the previous result
    return;
  }
  const int error = errno;
  if (error == EINVAL || error == ENOSYS || error == ENOTSUP) {  // no exchange on this fs
    const std::string old = stage_ + ".old";
    if (std::rename(dir_.c_str(), old.c_str()) == 0) {
      if (std::rename(stage_.c_str(), dir_.c_str()) == 0) {
        committed_ = true;
        fs::remove_all(old, ec);
        return;
      }
      std::rename(old.c_str(), dir_.c_str());
    }
  }
  for (const auto& name : carried) std::rename(path(name).c_str(), (fs::path(dir_) / name).c_str());
  ioFailure(dir_ + ": cannot put the result in place", error);
}

}  // namespace pemo
