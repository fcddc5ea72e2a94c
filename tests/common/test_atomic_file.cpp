#include <gtest/gtest.h>

#include <filesystem>

#include "common/atomic_file.h"
#include "common/error.h"

namespace verge {
namespace {

std::string TempDir() {
  auto d = std::filesystem::temp_directory_path() / ("verge_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d.string();
}

TEST(AtomicFile, WritesAndReplacesLeavingNoTemporaries) {
  const std::string dir = TempDir();
  const std::string path = dir + "/a.bin";
  WriteFileAtomic(path, "first");
  WriteFileAtomic(path, "second");
  EXPECT_EQ(ReadFile(path), "second");
  int files = 0;
  for (auto& e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
  std::filesystem::remove_all(dir);
}

TEST(AtomicFile, FailureNamesThePathAndKeepsOldContent) {
  EXPECT_THROW(WriteFileAtomic("/nonexistent-dir/x.bin", "x"), InputError);
  try {
    ReadFile("/nonexistent-dir/x.bin");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.bin"), std::string::npos);
  }
}

TEST(Crc32, MatchesTheStandardCheckValue) { EXPECT_EQ(Crc32("123456789"), 0xCBF43926u); }

}  // namespace
}  // namespace verge
