// ResultStage and DirLock: a result folder replaced whole, strays of killed writers removed,
// a user's files kept, concurrent writers in turn.

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <thread>

#include "pemo/core/atomic_file.hpp"
#include "pemo/core/dir_lock.hpp"
#include "pemo/core/error.hpp"
#include "pemo/core/result_stage.hpp"

namespace fs = std::filesystem;

namespace {

fs::path freshDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("pemo_core_stage_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

int entries(const fs::path& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

void writeResult(const fs::path& out, const std::string& id, const std::string& content) {
  pemo::ResultStage stage(out.string(), id);
  stage.createFolder("figures");
  stage.write("a.txt", content);
  stage.write("figures/b.txt", content + content);
  stage.commit();
}

TEST(CoreResultStage, CommitCreatesThenReplacesTheFolderWithItsManifest) {
  const auto root = freshDir("commit");
  const auto out = root / "result";
  writeResult(out, "run-1", "one");
  std::string id;
  auto files = pemo::readResultManifest(out.string(), &id);
  EXPECT_EQ(id, "run-1");
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0], std::make_pair(std::uintmax_t{3}, std::string("a.txt")));
  EXPECT_EQ(files[1], std::make_pair(std::uintmax_t{6}, std::string("figures/b.txt")));

  pemo::writeFileAtomically((out / "mine.txt").string(), "user");
  pemo::ResultStage second(out.string(), "run-2");
  second.write("a.txt", "two");
  second.commit();
  files = pemo::readResultManifest(out.string(), &id);
  EXPECT_EQ(id, "run-2");
  EXPECT_EQ(pemo::readTextFile((out / "a.txt").string()), "two");
  EXPECT_FALSE(fs::exists(out / "figures"));  // the old result's, not carried over
  EXPECT_EQ(pemo::readTextFile((out / "mine.txt").string()), "user");  // the user's, kept
  EXPECT_EQ(entries(root), 2) << "result and its lock file only";
}

TEST(CoreResultStage, WithoutCommitTheOldResultStaysAndTheStageGoes) {
  const auto root = freshDir("abandon");
  const auto out = root / "result";
  writeResult(out, "run-1", "one");
  {
    pemo::ResultStage stage(out.string(), "run-2");
    stage.write("a.txt", "half");
    EXPECT_TRUE(fs::exists(stage.path("a.txt")));
  }
  std::string id;
  pemo::readResultManifest(out.string(), &id);
  EXPECT_EQ(id, "run-1");
  EXPECT_EQ(pemo::readTextFile((out / "a.txt").string()), "one");
  EXPECT_EQ(entries(root), 2);
}

TEST(CoreResultStage, AKilledWritersStagingFolderIsRemovedByTheNext) {
  const auto root = freshDir("stale");
  fs::create_directories(root / ".result.stage-dead" / "figures");
  pemo::writeFileAtomically((root / ".result.stage-dead" / "x").string(), "x");
  writeResult(root / "result", "run-1", "one");
  EXPECT_FALSE(fs::exists(root / ".result.stage-dead"));
  EXPECT_EQ(entries(root), 2);
}

TEST(CoreResultStage, AFailedWriteNamesTheResultFileNotTheStage) {
  const auto root = freshDir("failed");
  pemo::ResultStage stage((root / "result").string(), "run-1");
  try {
    stage.write("no_such_folder/a.txt", "x");
    FAIL() << "expected an error";
  } catch (const pemo::IoError& e) {
    EXPECT_EQ(std::string(e.what()).rfind((root / "result" / "no_such_folder/a.txt").string(), 0),
              0u)
        << e.what();
  }
}

TEST(CoreResultStage, AFileWhereTheFolderShouldBeIsAnIoError) {
  const auto root = freshDir("file");
  pemo::writeFileAtomically((root / "result").string(), "x");
  EXPECT_THROW(pemo::ResultStage((root / "result").string(), "run-1"), pemo::IoError);
}

TEST(CoreDirLock, ASecondHolderWaitsUntilTheFirstReleases) {
  const auto root = freshDir("lock");
  const auto dir = (root / "result").string();
  auto first = std::make_unique<pemo::DirLock>(dir, nullptr);
  std::atomic<bool> waited{false}, held{false};
  std::thread second([&] {
    pemo::DirLock lock(dir, [&](bool firstCall) {
      if (firstCall) waited = true;
    });
    held = true;
  });
  while (!waited) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_FALSE(held);
  first.reset();
  second.join();
  EXPECT_TRUE(held);
}

TEST(CoreDirLock, AWaiterCanGiveUp) {
  const auto root = freshDir("give_up");
  const auto dir = (root / "result").string();
  pemo::DirLock first(dir, nullptr);
  EXPECT_THROW(pemo::DirLock(dir, [](bool) { throw pemo::IoError("gave up"); }), pemo::IoError);
}

}  // namespace
