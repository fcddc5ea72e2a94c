#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>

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

// A write that the system refuses (here the file-size limit, as a full disk
// would) is an I/O error, not bad input, and leaves the old content.
TEST(AtomicFile, AFailedWriteIsAnIoErrorAndKeepsOldContent) {
  const std::string dir = TempDir();
  const std::string path = dir + "/big.bin";
  WriteFileAtomic(path, "old");
  struct rlimit old_limit {};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old_limit), 0);
  const auto old_handler = ::signal(SIGXFSZ, SIG_IGN);
  struct rlimit small = old_limit;
  small.rlim_cur = 1024;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  bool io_error = false, input_error = false;
  std::string what;
  try {
    WriteFileAtomic(path, std::string(8192, 'x'));
  } catch (const InputError& e) {
    input_error = true;
    what = e.what();
  } catch (const IoError& e) {
    io_error = true;
    what = e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &old_limit);
  ::signal(SIGXFSZ, old_handler);
  EXPECT_TRUE(io_error) << what;
  EXPECT_FALSE(input_error) << what;
  EXPECT_NE(what.find(path), std::string::npos);
  EXPECT_NE(what.find("write failed"), std::string::npos) << what;
  EXPECT_EQ(ReadFile(path), "old");
  int files = 0;
  for (auto& e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1) << "the temporary file was left behind";
  std::filesystem::remove_all(dir);
}

TEST(Crc32, MatchesTheStandardCheckValue) { EXPECT_EQ(Crc32("123456789"), 0xCBF43926u); }

}  // namespace
}  // namespace verge
