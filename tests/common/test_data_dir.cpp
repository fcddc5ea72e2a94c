// common/data_dir.h: $VERGE_DATA_DIR, else an installed tree's share/verge
// next to the executable, else the source tree's deploy/ (a build tree: this
// test's own case). The installed case runs in tests/deploy/test_install.sh.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include "common/atomic_file.h"
#include "common/data_dir.h"
#include "common/error.h"

namespace verge {
namespace {

// Sets (or unsets) VERGE_DATA_DIR for one test and restores it after.
class DataDirEnv {
 public:
  explicit DataDirEnv(std::optional<std::string> value) {
    if (const char* old = std::getenv("VERGE_DATA_DIR")) old_ = old;
    if (value) ::setenv("VERGE_DATA_DIR", value->c_str(), 1);
    else ::unsetenv("VERGE_DATA_DIR");
  }
  ~DataDirEnv() {
    if (old_) ::setenv("VERGE_DATA_DIR", old_->c_str(), 1);
    else ::unsetenv("VERGE_DATA_DIR");
  }

 private:
  std::optional<std::string> old_;
};

std::string Canonical(const std::string& p) { return std::filesystem::weakly_canonical(p).string(); }

TEST(DataDir, BuildTreeFallsBackToTheSourceTreesDeployFolder) {
  DataDirEnv env(std::nullopt);
  EXPECT_EQ(DataDir(), Canonical(std::string(VERGE_SOURCE_DIR) + "/deploy"));
  EXPECT_EQ(DataDirOrigin(), "source tree");
  EXPECT_TRUE(std::filesystem::is_regular_file(DataPath("config/sim_head.yaml"))) << DataPath("config/sim_head.yaml");
  EXPECT_TRUE(std::filesystem::is_directory(RequireDataPath("qos")));
}

TEST(DataDir, EnvironmentVariableWinsAndIsMadeAbsolute) {
  const std::string dir = std::filesystem::temp_directory_path() / ("verge_data_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir + "/config/");
  DataDirEnv env(dir + "/");  // a trailing slash is dropped
  EXPECT_EQ(DataDir(), Canonical(dir));
  EXPECT_EQ(DataDirOrigin(), "$VERGE_DATA_DIR");
  EXPECT_EQ(DataPath("config/x.yaml"), Canonical(dir) + "/config/x.yaml");
  std::filesystem::remove_all(dir);
}

TEST(DataDir, MissingDataFilesNameThePathAndVergeDataDir) {
  DataDirEnv env("/nonexistent-verge-data");
  try {
    RequireDataPath("qos");
    FAIL() << "no error for a missing qos/";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("/nonexistent-verge-data/qos: does not exist"), std::string::npos) << what;
    EXPECT_NE(what.find("set VERGE_DATA_DIR"), std::string::npos) << what;
    EXPECT_NE(what.find("($VERGE_DATA_DIR)"), std::string::npos) << what;
  }
  // Reading a default file of the data folder says the same; any other missing file does not.
  try {
    ReadFile(DataPath("config/sim_head.yaml"));
    FAIL() << "no error for a missing data file";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("/nonexistent-verge-data/config/sim_head.yaml: no such file; data folder"), std::string::npos)
        << what;
  }
  EXPECT_EQ(MissingDataFileNote("/elsewhere/config/sim_head.yaml"), "");
  EXPECT_EQ(MissingDataFileNote("/nonexistent-verge-data-other/x.yaml"), "");  // a prefix is not the folder
}

}  // namespace
}  // namespace verge
