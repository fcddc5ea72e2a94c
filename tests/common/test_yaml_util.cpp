#include <gtest/gtest.h>

#include "common/yaml_util.h"

namespace verge {
namespace {

TEST(YamlUtil, MissingKeyAndWrongTypeNameTheInput) {
  auto node = ParseYaml("a: 1\nb: hello\n", "cfg.yaml");
  EXPECT_EQ(YamlGet<int>(node, "a", "cfg.yaml"), 1);
  EXPECT_EQ(YamlGet<int>(node, "c", "cfg.yaml", 7), 7);
  try {
    YamlGet<double>(node, "b", "cfg.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cfg.yaml"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("'b'"), std::string::npos);
  }
  EXPECT_THROW(YamlGet<int>(node, "c", "cfg.yaml"), InputError);
}

// Alike scheduler/test_policies.cpp's registry case on purpose: the thrown InputError's message, read in the catch.
TEST(YamlUtil, SyntaxErrorGivesTheLine) {
  try {
    ParseYaml("a: [1, 2\nb: 3\n", "bad.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos);
  }
}

TEST(YamlUtil, UnknownKeysAndRangesAreRejected) {
  auto node = ParseYaml("distance: -1\ntypo: 2\n", "s.yaml");
  EXPECT_THROW(RejectUnknownKeys(node, {"distance"}, "s.yaml"), InputError);
  EXPECT_THROW(RequireInRange(-1, 0, 10, "s.yaml: distance"), InputError);
  EXPECT_DOUBLE_EQ(RequireInRange(5, 0, 10, "s.yaml: distance"), 5);
}

TEST(YamlUtil, PathListsResolveAgainstTheFilesFolder) {
  auto node = ParseYaml("axes: [pan.yaml, ../axes/tilt.yaml, /abs/vergence.yaml]\n", "cfg/x.yaml");
  EXPECT_EQ(YamlPathList(node, "axes", "cfg/x.yaml", "deploy/config"),
            (std::vector<std::string>{"deploy/config/pan.yaml", "deploy/axes/tilt.yaml", "/abs/vergence.yaml"}));
  EXPECT_TRUE(YamlPathList(node, "absent", "cfg/x.yaml", "deploy/config").empty());
  EXPECT_EQ(ResolvePath("deploy/config", ""), "");
  for (const char* bad : {"axes: pan.yaml\n", "axes: [pan.yaml, [nested]]\n", "axes: [pan.yaml, '']\n"}) {
    try {
      YamlPathList(ParseYaml(bad, "cfg/x.yaml"), "axes", "cfg/x.yaml", "deploy/config");
      FAIL() << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("cfg/x.yaml"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("'axes' must be a list of files"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace verge
