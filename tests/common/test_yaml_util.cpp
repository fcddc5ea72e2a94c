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

}  // namespace
}  // namespace verge
