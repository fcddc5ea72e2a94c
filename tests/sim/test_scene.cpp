// Scene files and parameters: bad input gives an InputError naming
// the file, the key and the problem; the shipped scenes load.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "common/error.h"
#include "sim/scene.h"

namespace verge {
namespace {

const char* kGood = R"(
name: test
noise_class: natural
head: {focal_px: 620, baseline_m: 0.15}
sensor: {noise_sd_grey: 2, gain_right: 1.05}
target:
  distance_m: [0.3, 6.0]
  size_deg: 40
  yaw_deg: [-20, 20]
  texture: {type: natural, size_px: 256, seed: 3}
planes:
  - name: background
    centre_m: [0, 0, 10]
    width_m: 30
    height_m: 20
    texture: {type: periodic, period_px: 16, size_px: 256}
)";

std::string ErrorOf(const std::string& yaml) {
  try {
    ParseScene(yaml, "scene.yaml", "/nonexistent-texture-dir");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return s.replace(pos, from.size(), to);
}

TEST(Scene, AGoodSceneParsesAndInstantiatesWithinItsRanges) {
  const SceneSpec spec = ParseScene(kGood, "scene.yaml", "");
  EXPECT_EQ(spec.planes.size(), 1u);
  std::mt19937_64 rng(1);
  for (int i = 0; i < 50; ++i) {
    const Scene s = Instantiate(spec, rng);
    EXPECT_GE(s.target_distance_m, 0.3);
    EXPECT_LE(s.target_distance_m, 6.0);
    const auto p = s.GazePoint({});
    ASSERT_TRUE(p);
    EXPECT_NEAR(p->z(), s.target_distance_m, 0.4 * s.target_distance_m);  // slanted up to 20 deg
  }
}

TEST(Scene, NegativeDistanceIsRejectedNamingTheKey) {
  const std::string e = ErrorOf(Replace(kGood, "distance_m: [0.3, 6.0]", "distance_m: -1"));
  EXPECT_NE(e.find("scene.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("distance_m"), std::string::npos) << e;
  EXPECT_NE(e.find("positive"), std::string::npos) << e;
}

// Alike NegativeDistanceIsRejectedNamingTheKey on purpose: one rejected key a case.
TEST(Scene, ZeroFocalLengthIsRejectedNamingTheKey) {
  const std::string e = ErrorOf(Replace(kGood, "focal_px: 620", "focal_px: 0"));
  EXPECT_NE(e.find("scene.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("focal_px"), std::string::npos) << e;
}

TEST(Scene, AMissingPhotoTextureIsRejectedNamingTheFile) {
  const std::string e = ErrorOf(Replace(kGood, "{type: natural, size_px: 256, seed: 3}", "{type: photo, file: nope.jpg}"));
  EXPECT_NE(e.find("target.texture"), std::string::npos) << e;
  EXPECT_NE(e.find("nope.jpg"), std::string::npos) << e;
  EXPECT_NE(e.find("missing"), std::string::npos) << e;
}

TEST(Scene, OtherMistakesAreRejectedWithTheirKeys) {
  EXPECT_NE(ErrorOf(Replace(kGood, "size_deg: 40", "size_dge: 40")).find("unknown key 'size_dge'"), std::string::npos);
  EXPECT_NE(ErrorOf(Replace(kGood, "baseline_m: 0.15", "baseline_m: 0")).find("baseline_m"), std::string::npos);
  EXPECT_NE(ErrorOf(Replace(kGood, "type: periodic", "type: plaid")).find("'type'"), std::string::npos);
  EXPECT_NE(ErrorOf(Replace(kGood, "centre_m: [0, 0, 10]", "centre_m: [0, 0, -10]")).find("planes[0].centre_m"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Replace(kGood, "noise_sd_grey: 2", "noise_sd_grey: many")).find("noise_sd_grey"), std::string::npos);
  EXPECT_NE(ErrorOf(Replace(kGood, "distance_m: [0.3, 6.0]", "distance_m: [6.0, 0.3]")).find("distance_m"),
            std::string::npos);
  EXPECT_NE(ErrorOf("target: [1, 2\n").find("not valid YAML"), std::string::npos);
  EXPECT_NE(ErrorOf("name: x\n").find("'target'"), std::string::npos);
  EXPECT_THROW(LoadSceneFile("/nonexistent/scene.yaml", ""), InputError);
}

TEST(Scene, ShippedSceneFilesLoad) {
  const std::string dir = std::string(VERGE_SOURCE_DIR) + "/deploy/scenes";
  int n = 0;
  for (const auto& f : std::filesystem::directory_iterator(dir)) {
    if (f.path().extension() != ".yaml") continue;
    SCOPED_TRACE(f.path().string());
    // Photo scenes need tools/setup.sh's textures; check them only when present.
    try {
      const SceneSpec s = LoadSceneFile(f.path().string(), DefaultTextureDir());
      std::mt19937_64 rng(1);
      Instantiate(s, rng);
    } catch (const InputError& e) {
      const std::string what = e.what();
      if (what.find("texture file") == std::string::npos) ADD_FAILURE() << what;
    }
    ++n;
  }
  EXPECT_GE(n, 4);
}

TEST(Scene, MovingTargetsMoveBetweenCycles) {
  const SceneSpec spec = DefaultSceneSpec(NoiseClass::kMoving);
  std::mt19937_64 rng(2);
  const Scene s = Instantiate(spec, rng, 2.0);
  const StereoHead head(s.head);
  const HeadPose pose{0, 0, head.VergenceForDistance(2.0)};
  const auto t0 = s.Truth(head, pose, 0.0), t1 = s.Truth(head, pose, 0.7);
  ASSERT_TRUE(t0 && t1);
  EXPECT_NEAR(t0->offset_px, 0, 1e-9);
  EXPECT_GT(std::abs(t1->offset_px - t0->offset_px), 0.5);  // one 0.7 s cycle later the fixation is off
}

}  // namespace
}  // namespace verge
