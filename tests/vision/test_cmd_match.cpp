// `verge match` end to end: the JSON keys, the picture, the size rule, and
// exit status 2 with the file named for every kind of bad input. Needs the
// `verge` executable (built with the whole tree); skipped when it is absent.
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>
#include <regex>
#include <sys/wait.h>

#include "sim/texture.h"
#include "vision/synthetic_pair.h"

namespace verge {
namespace {

namespace fs = std::filesystem;

struct CmdResult {
  int status = -1;
  std::string out, err;
};

class CmdMatch : public ::testing::Test {
 protected:
  void SetUp() override {
    verge_ = fs::path(VERGE_BINARY_DIR) / "bin" / "verge";
    if (!fs::exists(verge_)) GTEST_SKIP() << "no " << verge_ << " (build the verge target)";
    dir_ = fs::temp_directory_path() / ("verge_cmd_match_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  CmdResult Verge(const std::string& args) const {
    const std::string err = Path("stderr.txt");
    const std::string cmd = verge_.string() + " " + args + " 2>" + err;
    CmdResult r;
    FILE* p = ::popen(cmd.c_str(), "r");
    std::array<char, 512> buf{};
    while (p && std::fgets(buf.data(), buf.size(), p)) r.out += buf.data();
    const int st = p ? ::pclose(p) : -1;
    r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    std::ifstream e(err);
    r.err.assign(std::istreambuf_iterator<char>(e), std::istreambuf_iterator<char>());
    return r;
  }
  void WritePair(cv::Size size, double shift, const std::string& l, const std::string& r) const {
    const cv::Mat tex = MakeNaturalTexture({size.width + size.width / 3, size.height + 16}, 4);
    auto [a, b] = test::SymmetricPair(tex, size, shift);
    ASSERT_TRUE(cv::imwrite(Path(l), a));
    ASSERT_TRUE(cv::imwrite(Path(r), b));
  }
  static double Number(const std::string& json, const std::string& key) {
    std::smatch m;
    const std::regex re("\"" + key + "\": (-?[0-9.]+)");
    if (!std::regex_search(json, m, re)) return std::nan("");
    return std::stod(m[1]);
  }
  fs::path verge_, dir_;
};

TEST_F(CmdMatch, JsonHasTheKeysAndThePictureIsWritten) {
  WritePair({512, 480}, 12.5, "l.png", "r.png");
  const CmdResult r = Verge("match " + Path("l.png") + " " + Path("r.png") + " --json --draw " + Path("m.png"));
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* key : {"p_px", "p_col", "p2_col", "column_px", "reliable", "score", "score2"})
    EXPECT_NE(r.out.find(std::string("\"") + key + "\":"), std::string::npos) << key << " in " << r.out;
  EXPECT_NEAR(Number(r.out, "p_px"), 12.5, 1.0) << r.out;
  EXPECT_EQ(Number(r.out, "column_px"), 8.0);
  const cv::Mat pic = cv::imread(Path("m.png"));
  ASSERT_FALSE(pic.empty());
  EXPECT_GT(pic.cols, 2 * 512);
}

// --matcher fixed: the same JSON keys, columns of the fixed layout (16 px at
// 512 x 480), and the picture of the cells that feed one column pair.
TEST_F(CmdMatch, FixedMatcherReportsItsColumnsAndDrawsThem) {
  WritePair({512, 480}, 20.0, "l.png", "r.png");
  const CmdResult r = Verge("match " + Path("l.png") + " " + Path("r.png") + " --matcher fixed --json --column 3 --draw " +
                            Path("f.png"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\"column_px\": 16"), std::string::npos) << r.out;
  EXPECT_FALSE(cv::imread(Path("f.png")).empty());
}

// A bad matcher name exits 2 naming the flag, in every command that takes it.
TEST_F(CmdMatch, BadMatcherFlagExitsTwoNamingTheFlag) {
  WritePair({512, 480}, 0.0, "l.png", "r.png");
  for (const std::string cmd : {"match " + Path("l.png") + " " + Path("r.png"), "train --out " + Path("out"),
                                "evaluate --out " + Path("out"), "calibrate --out " + Path("out")}) {
    const CmdResult r = Verge(cmd + " --matcher sparse");
    EXPECT_EQ(r.status, 2) << cmd << ": " << r.err;
    EXPECT_NE(r.err.find("--matcher"), std::string::npos) << cmd << ": " << r.err;
  }
  const CmdResult col = Verge("match " + Path("l.png") + " " + Path("r.png") + " --matcher fixed --column 40");
  EXPECT_EQ(col.status, 2);
  EXPECT_NE(col.err.find("--column"), std::string::npos) << col.err;
}

TEST_F(CmdMatch, LargerImagesAreScaledToFitTheFrame) {
  WritePair({1024, 960}, 40.0, "l.png", "r.png");  // 40 px there is 20 px at 512 x 480
  const CmdResult r = Verge("match " + Path("l.png") + " " + Path("r.png") + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NEAR(Number(r.out, "scale"), 0.5, 1e-6);
  EXPECT_NEAR(Number(r.out, "p_px"), 20.0, 1.0) << r.out;
}

TEST_F(CmdMatch, BadInputExitsTwoNamingTheFile) {
  WritePair({512, 480}, 0.0, "l.png", "r.png");
  WritePair({500, 480}, 0.0, "l500.png", "r500.png");
  WritePair({120, 100}, 0.0, "tiny_l.png", "tiny_r.png");
  std::ofstream(Path("empty.png")).close();
  std::ofstream(Path("text.png")) << "not an image";
  struct Bad {
    std::string left, right, words, named;
  };
  const std::vector<Bad> cases = {
      {"missing.png", "r.png", "no such file", "missing.png"},
      {"l.png", "empty.png", "empty", "empty.png"},
      {"text.png", "r.png", "cannot be decoded", "text.png"},
      {"l.png", "r500.png", "500x480", "r500.png"},
      {"tiny_l.png", "tiny_r.png", "too small", "tiny_l.png"},
  };
  for (const auto& c : cases) {
    const CmdResult r = Verge("match " + Path(c.left) + " " + Path(c.right));
    EXPECT_EQ(r.status, 2) << c.words << ": " << r.err;
    EXPECT_NE(r.err.find(c.words), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.named), std::string::npos) << r.err;
  }
  const CmdResult r = Verge("match " + Path("l.png"));  // RIGHT missing
  EXPECT_EQ(r.status, 2);
}


// `verge study reliability`: the factorial table is written for every matcher
// and class asked for, the dense matcher's bit is set on a textured plane and
// the literal fixed matcher's less often (docs/VISION.md "Measured"), and bad
// flags exit 2 naming the flag.
TEST_F(CmdMatch, StudyReliabilityWritesTheFactorialTable) {
  {
    std::ofstream(Path("plane.yaml")) << "name: plane\ntextures_per_class: 2\nclasses:\n  - {class: natural, share: 1}\n";
  }
  const std::string base = "study reliability --scenario " + Path("plane.yaml") + " --out " + Path("study");
  const CmdResult r = Verge(base + " --classes natural --matchers dense,fixed --pairs 40 --max-offset 24");
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream csv(Path("study/reliability.csv"));
  ASSERT_TRUE(csv.good());
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("matcher,class,bin_lo_px,", 0), 0u) << line;
  std::map<std::string, std::pair<double, double>> rel;  // matcher -> (reliable pairs, pairs)
  while (std::getline(csv, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    ASSERT_EQ(f.size(), 11u) << line;
    EXPECT_EQ(f[1], "natural");
    rel[f[0]].first += std::stod(f[4]) * std::stod(f[5]);
    rel[f[0]].second += std::stod(f[4]);
  }
  ASSERT_EQ(rel.size(), 2u);
  EXPECT_EQ(rel["dense"].second, 40);
  EXPECT_GE(rel["dense"].first / rel["dense"].second, 0.8);
  EXPECT_LT(rel["fixed"].first, rel["dense"].first);
  EXPECT_NE(r.out.find("Slope of the fraction reliable"), std::string::npos) << r.out;
  for (const auto& [flag, needle] : std::vector<std::pair<std::string, std::string>>{
           {" --pairs 0", "--pairs"}, {" --classes nothere", "nothere"}, {" --matchers sparse", "sparse"},
           {" --max-offset 900", "--max-offset"}}) {
    const CmdResult bad = Verge(base + flag);
    EXPECT_EQ(bad.status, 2) << flag;
    EXPECT_NE(bad.err.find(needle), std::string::npos) << flag << ": " << bad.err;
  }
}

}  // namespace
}  // namespace verge
