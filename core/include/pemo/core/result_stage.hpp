#pragma once

/// @file result_stage.hpp
/// A result folder of several files written as one unit: at any instant the folder holds the
/// previous complete result or the new complete one, never a mix.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "pemo/core/dir_lock.hpp"

namespace pemo {

/// A fresh run id: UTC time, process id and 32 random bits, e.g. "20261216T212300Z-4242-9f3a0c11".
std::string newRunId();

/// Builds a result in a staging folder `.<name>.stage-<runId>` beside the result folder `dir`
/// (same file system) and puts it in place with one rename (renameat2 RENAME_EXCHANGE; where
/// the file system lacks it, two renames with a moment of no folder in between). The result
/// folder's lock (DirLock) is held from construction to destruction, so concurrent writers take
/// turns and each result is one writer's. The manifest `result.manifest`, written last, names
/// the run id and every file of the result with its size:
///
///     pemo-result 1
///     run_id 20261216T212300Z-4242-9f3a0c11
///     1834 summary.json
///     ...
///
/// Entries of the old folder that are neither in its manifest nor in the new result (files a
/// user put there) are moved into the new result before the swap.
class ResultStage {
 public:
  /// Name of the manifest inside a result folder.
  static constexpr const char* kManifest = "result.manifest";

  /// Creates the parent folders, takes the lock (`whileWaiting` as for DirLock), removes staging
  /// folders that a killed writer left, and creates the empty staging folder.
  /// @throws pemo::IoError naming the folder that cannot be created or locked.
  ResultStage(const std::string& dir, std::string runId,
              const std::function<void(bool first)>& whileWaiting = {});
  /// Without commit(): removes the staging folder, leaving `dir` as it was. Releases the lock.
  ~ResultStage();
  ResultStage(const ResultStage&) = delete;
  ResultStage& operator=(const ResultStage&) = delete;

  const std::string& runId() const { return runId_; }
  /// The result folder as it will be named once committed (symbolic links resolved).
  const std::string& dir() const { return dir_; }
  /// The staging path of `relative` (a file or folder of the result).
  std::string path(const std::string& relative) const;
  /// Creates the folder `relative` in the stage.
  void createFolder(const std::string& relative);
  /// Writes the file `relative` of the result (writeWholeFile) and lists it in the manifest.
  void write(const std::string& relative, const std::string& content);
  /// Lists a file that someone else (gnuplot) wrote into the stage at path(relative).
  void adopt(const std::string& relative);
  /// Writes the manifest and swaps the stage into place; the previous result is removed.
  /// @throws pemo::IoError naming the folder when a rename fails (`dir` is then unchanged).
  void commit();

 private:
  void carryForeignEntries(std::vector<std::string>& carried) const;

  std::string dir_;
  std::string parent_;
  std::string name_;
  std::string runId_;
  std::string stage_;
  std::unique_ptr<DirLock> lock_;
  std::vector<std::pair<std::uintmax_t, std::string>> files_;
  bool committed_ = false;
};

/// Replaces the file `relative` of the committed result at `dir` (animation.html redrawn by
/// `pemo animate`) under the folder's lock: the file is written atomically, then the manifest
/// with its new size, run id and the other entries kept, so the manifest stays true of the
/// folder. A folder without a manifest gets the file only. `whileWaiting` as for DirLock.
/// @throws pemo::IoError naming the file that cannot be written.
void replaceResultFile(const std::string& dir, const std::string& relative,
                       const std::string& content,
                       const std::function<void(bool first)>& whileWaiting = {});

/// The files of the manifest at `dir`/result.manifest (its run id in `runId`); empty when there
/// is none or it is not a pemo manifest.
std::vector<std::pair<std::uintmax_t, std::string>> readResultManifest(
    const std::string& dir, std::string* runId = nullptr);

}  // namespace pemo
