// A training/evaluation scenario (YAML, deploy/scenarios/*.yaml): which scene
// classes appear and how often, target distances, the starting vergence error,
// textures, noise levels and the seed. `verge train` and `verge evaluate`
// take one, so that users can learn and evaluate for their own conditions.
//
//   name: default
//   seed: 1
//   distance_m: [0.3, 6.0]
//   start_error_deg: [-8, 8]        # total vergence error at trial start, uniform
//   sensor_noise_sd: 2.0            # grey levels, every scene
//   textures_per_class: 16          # distinct textures drawn per class (a pool)
//   classes:
//     - {class: natural, share: 0.40}
//     - {class: photo, share: 0.25, photos: [baboon.jpg, fruits.jpg]}
//     - {class: low_contrast, share: 0.12}
//     - {class: periodic, share: 0.12}
//     - {class: moving, share: 0.11}
//     - {class: natural, share: 0.1, scene_file: ../scenes/slanted.yaml}
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "sim/scene.h"

namespace verge {

struct ScenarioClass {
  std::string label;     // natural, photo, low_contrast, periodic, moving (or the scene file's name)
  double share = 0.0;    // normalised to sum 1 on load
  bool hard = false;     // a noise class of the paper (low contrast, periodic, moving)
  SceneSpec spec;
  std::vector<std::string> photos;  // photo class: files in the texture folder
};

struct Scenario {
  std::string name = "default";
  uint64_t seed = 1;
  double distance_min_m = 0.3, distance_max_m = 6.0;
  double start_error_min_deg = -8.0, start_error_max_deg = 8.0;
  double sensor_noise_sd = 2.0;
  int textures_per_class = 16;
  std::vector<ScenarioClass> classes;

  double hard_share() const;
  // Picks a class index by share.
  int DrawClass(std::mt19937_64& rng) const;
};

// Throws InputError naming the file and key on any bad field (unknown class,
// shares not positive, distance range empty or non-positive, missing photo).
Scenario LoadScenario(const std::string& path, const std::string& texture_dir);
Scenario ParseScenario(const std::string& yaml_text, const std::string& name, const std::string& texture_dir,
                       const std::string& base_dir);
// A scenario of procedural textures only (no downloads): the tests' default.
Scenario ProceduralScenario(bool include_hard = true);

}  // namespace verge
