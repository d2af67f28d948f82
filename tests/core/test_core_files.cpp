#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "pemo/core/atomic_file.hpp"
#include "pemo/core/error.hpp"

namespace fs = std::filesystem;

namespace {

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("pemo_core_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(CoreFiles, AtomicWriteReplacesContentAndLeavesNoTemporary) {
  const fs::path dir = freshDir("atomic");
  const std::string path = (dir / "a.txt").string();
  pemo::writeFileAtomically(path, "first");
  pemo::writeFileAtomically(path, "second");
  EXPECT_EQ(pemo::readTextFile(path), "second");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1);
}

TEST(CoreFiles, WriteIntoMissingFolderIsAnIoErrorNamingThePath) {
  const std::string path = "/nonexistent_pemo_dir/x.json";
  try {
    pemo::writeFileAtomically(path, "x");
    FAIL() << "expected an error";
  } catch (const pemo::IoError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": cannot write (", 0), 0u) << e.what();
  }
}

TEST(CoreFiles, ReadNamesFoldersAndDevices) {
  try {
    pemo::readTextFile("/dev/null");
    FAIL() << "expected an error";
  } catch (const pemo::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a regular file (a device"), std::string::npos);
  }
  try {
    pemo::readTextFile(fs::temp_directory_path().string());
    FAIL() << "expected an error";
  } catch (const pemo::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is a folder"), std::string::npos);
  }
}

TEST(CoreFiles, ReadRejectsMissingFilesFoldersAndOversizeFiles) {
  const fs::path dir = freshDir("read");
  EXPECT_THROW(pemo::readTextFile((dir / "missing").string()), pemo::InputError);
  EXPECT_THROW(pemo::readTextFile(dir.string()), pemo::InputError);
  const std::string big = (dir / "big").string();
  std::ofstream(big) << std::string(100, 'x');
  EXPECT_THROW(pemo::readTextFile(big, 99), pemo::InputError);
  EXPECT_EQ(pemo::readTextFile(big, 100).size(), 100u);
}

}  // namespace
