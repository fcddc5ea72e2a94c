#include "rig/scenario.h"

#include <fmt/format.h>

#include <filesystem>
#include <numeric>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/yaml_util.h"

namespace verge {
namespace {

ScenarioClass BuiltinClass(const std::string& label, const std::string& where, const std::string& texture_dir) {
  ScenarioClass c;
  c.label = label;
  if (label == "natural" || label == "photo") {
    c.spec = DefaultSceneSpec(NoiseClass::kNatural);
  } else if (label == "low_contrast") {
    c.spec = DefaultSceneSpec(NoiseClass::kLowContrast);
    c.hard = true;
  } else if (label == "periodic") {
    c.spec = DefaultSceneSpec(NoiseClass::kPeriodic);
    c.hard = true;
  } else if (label == "moving") {
    c.spec = DefaultSceneSpec(NoiseClass::kMoving);
    c.hard = true;
  } else {
    throw InputError(where, "unknown class '" + label + "' (natural, photo, low_contrast, periodic, moving)");
  }
  c.spec.texture_dir = texture_dir;
  return c;
}

}  // namespace

double Scenario::hard_share() const {
  double s = 0;
  for (const auto& c : classes) s += c.hard ? c.share : 0.0;
  return s;
}

int Scenario::DrawClass(std::mt19937_64& rng) const {
  double u = std::uniform_real_distribution<double>(0, 1)(rng);
  for (size_t i = 0; i < classes.size(); ++i) {
    if ((u -= classes[i].share) <= 0) return static_cast<int>(i);
  }
  return static_cast<int>(classes.size()) - 1;
}

Scenario ParseScenario(const std::string& text, const std::string& name, const std::string& texture_dir,
                       const std::string& base_dir) {
  const YAML::Node doc = ParseYaml(text, name);
  if (!doc.IsMap()) throw InputError(name, "a scenario must be a YAML mapping");
  RejectUnknownKeys(doc, {"name", "seed", "distance_m", "start_error_deg", "start_vergence", "fixation_spread_deg", "drive",
                          "sensor_noise_sd", "textures_per_class", "classes", "description", "matcher"},
                    name);
  Scenario s;
  s.name = YamlGet<std::string>(doc, "name", name, std::filesystem::path(name).stem().string());
  s.seed = YamlGet<uint64_t>(doc, "seed", name, uint64_t{1});
  auto pair = [&](const char* key, double lo, double hi) {
    const YAML::Node n = doc[key];
    if (!n) return std::make_pair(lo, hi);
    if (!n.IsSequence() || n.size() != 2) throw InputError(name, std::string("'") + key + "' must be [min, max]");
    try {
      return std::make_pair(n[0].as<double>(), n[1].as<double>());
    } catch (const YAML::Exception&) {
      throw InputError(name, std::string("'") + key + "' must hold two numbers");
    }
  };
  std::tie(s.distance_min_m, s.distance_max_m) = pair("distance_m", s.distance_min_m, s.distance_max_m);
  if (!(s.distance_min_m > 0.05 && s.distance_max_m >= s.distance_min_m && s.distance_max_m <= 1000)) {
    throw InputError(name, fmt::format("distance_m must satisfy 0.05 < min <= max <= 1000, got [{:g}, {:g}]",
                                       s.distance_min_m, s.distance_max_m));
  }
  std::tie(s.start_error_min_deg, s.start_error_max_deg) =
      pair("start_error_deg", s.start_error_min_deg, s.start_error_max_deg);
  if (!(s.start_error_min_deg <= s.start_error_max_deg) || std::abs(s.start_error_min_deg) > 30 ||
      std::abs(s.start_error_max_deg) > 30) {
    throw InputError(name, "start_error_deg must be [min, max] within [-30, 30]");
  }
  const std::string start = YamlGet<std::string>(doc, "start_vergence", name, "error");
  if (start == "error") {
    s.start_vergence = StartVergence::kError;
  } else if (start == "fixation") {
    s.start_vergence = StartVergence::kFixation;
  } else {
    throw InputError(name, "start_vergence must be 'error' or 'fixation', got '" + start + "'");
  }
  s.fixation_spread_deg =
      RequireInRange(YamlGet<double>(doc, "fixation_spread_deg", name, 0.0), 0, 15, name + ": fixation_spread_deg");
  if (const YAML::Node d = doc["drive"]) {
    const std::string w = name + ": drive";
    if (!d.IsMap()) throw InputError(w, "must be a mapping");
    RejectUnknownKeys(d, {"backlash_deg", "gain_error_sd"}, w);
    s.drive.backlash_deg = RequireInRange(YamlGet<double>(d, "backlash_deg", w, s.drive.backlash_deg), 0, 2, w + ".backlash_deg");
    s.drive.gain_error_sd = RequireInRange(YamlGet<double>(d, "gain_error_sd", w, s.drive.gain_error_sd), 0, 0.3, w + ".gain_error_sd");
  }
  s.sensor_noise_sd = RequireInRange(YamlGet<double>(doc, "sensor_noise_sd", name, 2.0), 0, 50, name + ": sensor_noise_sd");
  s.matcher = ParseMatcherKind(YamlGet<std::string>(doc, "matcher", name, "dense"), name + ": matcher");
  s.textures_per_class = YamlGet<int>(doc, "textures_per_class", name, 16);
  if (s.textures_per_class < 1 || s.textures_per_class > 1000) throw InputError(name, "textures_per_class must be 1..1000");
  const YAML::Node classes = doc["classes"];
  if (!classes || !classes.IsSequence() || classes.size() == 0) throw InputError(name, "needs a non-empty list 'classes'");
  for (size_t i = 0; i < classes.size(); ++i) {
    const std::string where = fmt::format("{}: classes[{}]", name, i);
    const YAML::Node c = classes[i];
    RejectUnknownKeys(c, {"class", "share", "photos", "scene_file"}, where);
    ScenarioClass sc = BuiltinClass(YamlGet<std::string>(c, "class", where), where, texture_dir);
    sc.share = YamlGet<double>(c, "share", where);
    if (!(sc.share > 0)) throw InputError(where, "share must be > 0");
    if (c["scene_file"]) {
      std::filesystem::path f = YamlGet<std::string>(c, "scene_file", where);
      if (f.is_relative()) f = std::filesystem::path(base_dir) / f;
      const bool hard = sc.hard;
      sc.spec = LoadSceneFile(f.string(), texture_dir);
      sc.hard = hard;
      sc.label += ":" + f.stem().string();
    }
    if (sc.label == "photo") {
      if (!c["photos"] || !c["photos"].IsSequence() || c["photos"].size() == 0) {
        throw InputError(where, "a photo class needs a list 'photos' of image files");
      }
      for (const auto& p : c["photos"]) {
        const std::string file = p.as<std::string>();
        const std::filesystem::path full = std::filesystem::path(texture_dir) / file;
        if (!std::filesystem::exists(full)) {
          throw InputError(where, "photo '" + full.string() + "' not found (tools/setup.sh extracts opencv-doc's examples)");
        }
        sc.photos.push_back(file);
      }
      sc.spec.target.texture.kind = TextureSpec::Kind::kPhoto;
      sc.spec.target.texture.file = sc.photos.front();
    }
    sc.spec.sensor.noise_sd_grey = s.sensor_noise_sd;
    sc.spec.target.distance_m = {s.distance_min_m, s.distance_max_m};
    s.classes.push_back(std::move(sc));
  }
  const double total = std::accumulate(s.classes.begin(), s.classes.end(), 0.0,
                                       [](double a, const ScenarioClass& c) { return a + c.share; });
  for (auto& c : s.classes) c.share /= total;
  return s;
}

Scenario LoadScenario(const std::string& path, const std::string& texture_dir) {
  return ParseScenario(ReadFile(path), path, texture_dir, std::filesystem::path(path).parent_path().string());
}

Scenario ProceduralScenario(bool include_hard) {
  std::string yaml = "name: procedural\nclasses:\n  - {class: natural, share: 0.6}\n";
  if (include_hard) yaml += "  - {class: low_contrast, share: 0.14}\n  - {class: periodic, share: 0.13}\n  - {class: moving, share: 0.13}\n";
  return ParseScenario(yaml, include_hard ? "procedural" : "procedural-textured", DefaultTextureDir(), ".");
}

}  // namespace verge
