// A training/evaluation scenario (YAML, deploy/scenarios/*.yaml): which scene
// classes appear and how often, target distances, the starting vergence error,
// textures, noise levels and the seed. `verge train` and `verge evaluate`
// take one, so that users can learn and evaluate for their own conditions.
//
//   name: default
//   seed: 1
//   distance_m: [0.3, 6.0]          # target distance, uniform in [min, max]
//   start_error_deg: [-8, 8]        # total vergence error at trial start, uniform
//                                   # either key may instead list exact values,
//                                   # one drawn per trial with equal chances:
//                                   #   start_error_deg: {values: [-4, -1, 1, 4]}
//   start_vergence: error           # or 'fixation': the head starts verged on a
//                                   # point at an independent random distance
//   fixation_spread_deg: 6          # gaze lands up to 6 deg off the target's centre
//   drive: {backlash_deg: 0.2, gain_error_sd: 0.03}   # transmission imperfection
//   sensor_noise_sd: 2.0            # grey levels, every scene
//   matcher: dense                  # or fixed: the stereo matcher (vision/fovea.h MatcherKind)
//   textures_per_class: 16          # distinct textures drawn per class (a pool)
//   classes:
//     - {class: natural, share: 0.40}
//     - {class: photo, share: 0.25, photos: [baboon.jpg, fruits.jpg]}
//     - {class: low_contrast, share: 0.12}
//     - {class: periodic, share: 0.12}
//     - {class: moving, share: 0.11}
//     - {class: natural, share: 0.1, scene_file: ../scenes/slanted.yaml}
//     - {class: clutter, share: 0.2, photos: [baboon.jpg], surfaces: [2, 6], ...}   # ClutterSpec's keys
//     - {class: real_depth, share: 0.1, left: aloeL.jpg, right: aloeR.jpg, disparity: aloeGT.png}
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "sim/depth_scene.h"
#include "sim/scene.h"
#include "vision/fovea.h"

namespace verge {

struct ScenarioClass {
  std::string label;     // natural, photo, low_contrast, periodic, moving, clutter, real_depth (or the scene file's name)
  double share = 0.0;    // normalised to sum 1 on load
  bool hard = false;     // a noise class of the paper (low contrast, periodic, moving)
  SceneSpec spec;
  std::vector<std::string> photos;  // photo class: files in the texture folder; clutter: optional
  std::optional<ClutterSpec> clutter;          // set for the clutter class
  std::optional<RealDepthSpec> real_depth;     // set for the real_depth class
  std::shared_ptr<const DepthPhoto> depth_photo;  // real_depth: the pair, read on load
};

// Whether a class name is one of the paper's noise classes (low_contrast,
// periodic, moving): what Scenario::hard_share() counts.
bool IsHardClass(const std::string& class_name);

// Imperfection of the vergence transmission (motor -> camera) applied by the
// rig to the drive emulator's DriveModel (sim/drive_model.h, SettlingModel).
// The defaults are those of a geared head like the paper's (docs/SIMULATOR.md
// "Drive imperfection"); `drive: {backlash_deg: 0, gain_error_sd: 0}` is the exact drive.
struct DriveImperfection {
  double backlash_deg = 0.2;    // total play (deg of total vergence: 0.1 deg per camera)
  double gain_error_sd = 0.03;  // relative sd of the effective gain, redrawn every trial
};

// How a trial's starting vergence is drawn.
enum class StartVergence {
  kError,     // fixating vergence - U(start_error_deg)
  kFixation,  // the vergence fixating an independent distance drawn like the target's
              // (the head was verged on something else), then clamped to the axis range
};

struct Scenario {
  std::string name = "default";
  uint64_t seed = 1;
  // A range (uniform), or, when the list is not empty, exact values (each
  // with equal chances; min and max are then the list's extremes).
  double distance_min_m = 0.3, distance_max_m = 6.0;
  std::vector<double> distance_values_m;
  double start_error_min_deg = -8.0, start_error_max_deg = 8.0;
  std::vector<double> start_error_values_deg;
  StartVergence start_vergence = StartVergence::kError;
  // The gaze lands on a random point of the target, up to this many degrees
  // off its centre in x and y (uniform): the paper's head was pointed at a
  // random direction. 0: always the centre (the target still covers the fovea
  // for spreads up to (size_deg - 23 deg) / 2).
  double fixation_spread_deg = 0.0;
  DriveImperfection drive;
  double sensor_noise_sd = 2.0;
  // The stereo matcher the rig runs (SimRig sets RigConfig::fovea.matcher
  // from it); tools' --matcher flags override it.
  MatcherKind matcher = MatcherKind::kDense;
  int textures_per_class = 16;
  std::vector<ScenarioClass> classes;

  double hard_share() const;
  // Picks a class index by share.
  int DrawClass(std::mt19937_64& rng) const;
  // A target distance (m) and a starting error (deg of total vergence), from
  // the range or the list (one draw of `rng` for a range).
  double DrawDistance(std::mt19937_64& rng) const;
  double DrawStartError(std::mt19937_64& rng) const;
};

// Throws InputError naming the file and key on any bad field (unknown class,
// shares not positive, distance range empty or non-positive, missing photo).
Scenario LoadScenario(const std::string& path, const std::string& texture_dir);
Scenario ParseScenario(const std::string& yaml_text, const std::string& name, const std::string& texture_dir,
                       const std::string& base_dir);
// A scenario of procedural textures only (no downloads): the tests' default.
Scenario ProceduralScenario(bool include_hard = true);

}  // namespace verge
