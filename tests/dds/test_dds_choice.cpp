// dds/dds_choice.h: the one rule every process follows for its DDS domain and
// QoS profile (flag, then environment, then file, then default), and the
// errors that name where a bad value came from.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "common/error.h"
#include "dds/dds_choice.h"

namespace verge::dds {
namespace {

namespace fs = std::filesystem;

// A QoS folder of its own (profiles a.xml and b.xml exist), and no
// VERGE_DDS_DOMAIN / VERGE_QOS_PROFILE from the caller's environment.
// Alike vision/test_image_io.cpp's fixture on purpose: a folder of its own per test process.
class DdsChoiceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("verge_dds_choice_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    for (const char* name : {"a.xml", "b.xml", "loopback.xml"}) std::ofstream(dir_ / name) << "<dds/>\n";
    ::setenv("VERGE_QOS_DIR", dir_.c_str(), 1);
    ::unsetenv("VERGE_DDS_DOMAIN");
    ::unsetenv("VERGE_QOS_PROFILE");
  }
  void TearDown() override {
    ::unsetenv("VERGE_QOS_DIR");
    ::unsetenv("VERGE_DDS_DOMAIN");
    ::unsetenv("VERGE_QOS_PROFILE");
    fs::remove_all(dir_);
  }
  static DdsChoice FromFile(const std::string& yaml) {
    DdsChoice c;
    ReadDdsKeys(YAML::Load(yaml), "proc.yaml", c);
    return c;
  }
  static std::string ErrorOf(const DdsChoice& file, const DdsFlags& flags) {
    try {
      ResolveDds(file, flags);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST_F(DdsChoiceTest, DefaultThenFileThenEnvironmentThenFlag) {
  DdsChoice c = ResolveDds({}, {});
  EXPECT_EQ(c.domain_id, 0);
  EXPECT_EQ(c.qos_profile, "loopback");
  EXPECT_EQ(c.profile_from, "default");

  const DdsChoice file = FromFile("domain: 3\nqos_profile: a\n");
  c = ResolveDds(file, {});
  EXPECT_EQ(c.domain_id, 3);
  EXPECT_EQ(c.qos_profile, "a");
  EXPECT_EQ(c.profile_from, "proc.yaml: qos_profile");

  ::setenv("VERGE_DDS_DOMAIN", "5", 1);
  ::setenv("VERGE_QOS_PROFILE", "b", 1);
  c = ResolveDds(file, {});
  EXPECT_EQ(c.domain_id, 5);
  EXPECT_EQ(c.qos_profile, "b");
  EXPECT_EQ(c.domain_from, "VERGE_DDS_DOMAIN");
  EXPECT_EQ(c.profile_from, "VERGE_QOS_PROFILE");

  c = ResolveDds(file, DdsFlags{.domain = 9, .qos_profile = "a"});
  EXPECT_EQ(c.domain_id, 9);
  EXPECT_EQ(c.qos_profile, "a");
  EXPECT_EQ(c.domain_from, "--domain");
  EXPECT_EQ(c.profile_from, "--qos-profile");
  EXPECT_NE(Describe(c).find("domain=9 domain_from=--domain qos_profile=a profile_from=--qos-profile"), std::string::npos);
}

TEST_F(DdsChoiceTest, AbsentKeysKeepTheDefault) {
  const DdsChoice c = ResolveDds(FromFile("other: 1\n"), {});
  EXPECT_EQ(c.domain_id, 0);
  EXPECT_EQ(c.domain_from, "default");
  EXPECT_EQ(c.qos_profile, "loopback");
}

TEST_F(DdsChoiceTest, BadValuesNameTheirSource) {
  EXPECT_NE(ErrorOf({}, DdsFlags{.qos_profile = "field"}).find("--qos-profile"), std::string::npos);
  EXPECT_NE(ErrorOf({}, DdsFlags{.qos_profile = "field"}).find("field.xml does not exist"), std::string::npos);
  EXPECT_NE(ErrorOf({}, DdsFlags{.qos_profile = "../a"}).find("is not a profile name"), std::string::npos);
  EXPECT_NE(ErrorOf(FromFile("domain: 300\n"), {}).find("proc.yaml: domain"), std::string::npos);
  EXPECT_NE(ErrorOf(FromFile("qos_profile: nosuch\n"), {}).find("proc.yaml: qos_profile"), std::string::npos);
  ::setenv("VERGE_QOS_PROFILE", "nosuch", 1);
  EXPECT_NE(ErrorOf({}, {}).find("VERGE_QOS_PROFILE"), std::string::npos);
  ::unsetenv("VERGE_QOS_PROFILE");
  ::setenv("VERGE_DDS_DOMAIN", "x7", 1);
  EXPECT_NE(ErrorOf({}, {}).find("VERGE_DDS_DOMAIN"), std::string::npos);
  EXPECT_THROW(ReadDdsKeys(YAML::Load("domain: [1]\n"), "proc.yaml", *std::make_unique<DdsChoice>()), InputError);
}

}  // namespace
}  // namespace verge::dds
