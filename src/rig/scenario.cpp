#include "rig/scenario.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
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
  if (label == "natural" || label == "photo" || label == "clutter" || label == "real_depth") {
    c.spec = DefaultSceneSpec(NoiseClass::kNatural);
  } else if (label == "low_contrast") {
    c.spec = DefaultSceneSpec(NoiseClass::kLowContrast);
  } else if (label == "periodic") {
    c.spec = DefaultSceneSpec(NoiseClass::kPeriodic);
  } else if (label == "moving") {
    c.spec = DefaultSceneSpec(NoiseClass::kMoving);
  } else {
    throw InputError(where, "unknown class '" + label + "' (natural, photo, low_contrast, periodic, moving, clutter, real_depth)");
  }
  c.spec.texture_dir = texture_dir;
  return c;
}

const std::vector<std::string> kClutterKeys = {
    "wall_distance_m", "wall_yaw_deg", "wall_pitch_deg", "wall_size_rel", "surfaces", "surface_distance_m",
    "surface_size_m", "surface_spread_deg", "surface_yaw_deg", "surface_pitch_deg", "photo_share",
    "surface_texture_px", "wall_texture_px"};
const std::vector<std::string> kRealDepthKeys = {"left", "right", "disparity", "disparity_scale", "photo_focal_px",
                                                 "window_px"};

ClutterSpec ParseClutter(const YAML::Node& c, const std::string& where) {
  ClutterSpec k;
  k.wall_distance_m = GetRange(c, "wall_distance_m", where, k.wall_distance_m);
  k.wall_yaw_deg = GetRange(c, "wall_yaw_deg", where, k.wall_yaw_deg);
  k.wall_pitch_deg = GetRange(c, "wall_pitch_deg", where, k.wall_pitch_deg);
  k.wall_size_rel = YamlGet<double>(c, "wall_size_rel", where, k.wall_size_rel);
  const Range n = GetRange(c, "surfaces", where, Range{double(k.surfaces_min), double(k.surfaces_max)});
  RequireInRange(n.hi, 0, 32, where + ": surfaces");
  if (n.lo < 0 || n.lo != std::floor(n.lo) || n.hi != std::floor(n.hi))
    throw InputError(where + ": surfaces", "must be whole numbers [min, max] within [0, 32]");
  k.surfaces_min = int(n.lo);
  k.surfaces_max = int(n.hi);
  k.surface_distance_m = GetRange(c, "surface_distance_m", where, k.surface_distance_m);
  k.surface_size_m = GetRange(c, "surface_size_m", where, k.surface_size_m);
  k.surface_spread_deg = YamlGet<double>(c, "surface_spread_deg", where, k.surface_spread_deg);
  k.surface_yaw_deg = GetRange(c, "surface_yaw_deg", where, k.surface_yaw_deg);
  k.surface_pitch_deg = GetRange(c, "surface_pitch_deg", where, k.surface_pitch_deg);
  k.photo_share = YamlGet<double>(c, "photo_share", where, k.photo_share);
  k.surface_texture_px = YamlGet<int>(c, "surface_texture_px", where, k.surface_texture_px);
  k.wall_texture_px = YamlGet<int>(c, "wall_texture_px", where, k.wall_texture_px);
  ValidateClutterSpec(k, where);
  return k;
}

RealDepthSpec ParseRealDepth(const YAML::Node& c, const std::string& where) {
  RealDepthSpec r;
  r.left = YamlGet<std::string>(c, "left", where, r.left);
  r.right = YamlGet<std::string>(c, "right", where, r.right);
  r.disparity = YamlGet<std::string>(c, "disparity", where, r.disparity);
  r.disparity_scale = YamlGet<double>(c, "disparity_scale", where, r.disparity_scale);
  r.photo_focal_px = YamlGet<double>(c, "photo_focal_px", where, r.photo_focal_px);
  if (const YAML::Node w = c["window_px"]) {
    if (!w.IsSequence() || w.size() != 2) throw InputError(where + ": window_px", "must be [x, y] in photo pixels");
    try {
      r.window_x_px = w[0].as<double>();
      r.window_y_px = w[1].as<double>();
    } catch (const YAML::Exception&) {
      throw InputError(where + ": window_px", "must hold two numbers");
    }
  }
  ValidateRealDepthSpec(r, where);
  return r;
}

}  // namespace

bool IsHardClass(const std::string& class_name) {
  return class_name == "low_contrast" || class_name == "periodic" || class_name == "moving";
}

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

namespace {
double DrawFrom(double lo, double hi, const std::vector<double>& values, std::mt19937_64& rng) {
  if (values.empty()) return std::uniform_real_distribution<double>(lo, hi)(rng);
  return values[std::uniform_int_distribution<size_t>(0, values.size() - 1)(rng)];
}
}  // namespace

double Scenario::DrawDistance(std::mt19937_64& rng) const {
  return DrawFrom(distance_min_m, distance_max_m, distance_values_m, rng);
}

double Scenario::DrawStartError(std::mt19937_64& rng) const {
  return DrawFrom(start_error_min_deg, start_error_max_deg, start_error_values_deg, rng);
}

// long: one block per key of the scenario file (docs/SIMULATOR.md), in its order.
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
  // [min, max], or {values: [v, ...]} (exact values; min and max become their extremes).
  auto range = [&](const char* key, double* lo, double* hi, std::vector<double>* values) {
    const YAML::Node n = doc[key];
    if (!n) return;
    const std::string what = std::string("'") + key + "'";
    const std::string form = " must be [min, max] or {values: [v, ...]}";
    try {
      if (n.IsSequence() && n.size() == 2) {
        *lo = n[0].as<double>(), *hi = n[1].as<double>();
        if (!std::isfinite(*lo) || !std::isfinite(*hi)) throw InputError(name, what + " holds a non-finite number");
        return;
      }
      if (!n.IsMap()) throw InputError(name, what + form);
      RejectUnknownKeys(n, {"values"}, name + ": " + key);
      const YAML::Node v = n["values"];
      if (!v || !v.IsSequence() || v.size() == 0) throw InputError(name, what + ": 'values' must be a non-empty list");
      for (const auto& x : v) {
        values->push_back(x.as<double>());
        if (!std::isfinite(values->back())) throw InputError(name, what + ": 'values' holds a non-finite number");
      }
      *lo = *std::min_element(values->begin(), values->end());
      *hi = *std::max_element(values->begin(), values->end());
    } catch (const YAML::Exception&) {
      throw InputError(name, what + " must hold numbers");
    }
  };
  range("distance_m", &s.distance_min_m, &s.distance_max_m, &s.distance_values_m);
  if (!(s.distance_min_m > 0.05 && s.distance_max_m >= s.distance_min_m && s.distance_max_m <= 1000)) {
    throw InputError(name, fmt::format("distance_m must satisfy 0.05 < min <= max <= 1000, got [{:g}, {:g}]",
                                       s.distance_min_m, s.distance_max_m));
  }
  range("start_error_deg", &s.start_error_min_deg, &s.start_error_max_deg, &s.start_error_values_deg);
  if (!(s.start_error_min_deg <= s.start_error_max_deg) || std::abs(s.start_error_min_deg) > 30 ||
      std::abs(s.start_error_max_deg) > 30) {
    throw InputError(name, fmt::format("start_error_deg must lie within [-30, 30] with min <= max, got [{:g}, {:g}]",
                                       s.start_error_min_deg, s.start_error_max_deg));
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
    const std::string cls = YamlGet<std::string>(c, "class", where);
    std::vector<std::string> keys = {"class", "share", "photos", "scene_file"};
    if (cls == "clutter") keys = {"class", "share", "photos"}, keys.insert(keys.end(), kClutterKeys.begin(), kClutterKeys.end());
    if (cls == "real_depth") keys = {"class", "share"}, keys.insert(keys.end(), kRealDepthKeys.begin(), kRealDepthKeys.end());
    RejectUnknownKeys(c, keys, where);
    ScenarioClass sc = BuiltinClass(cls, where, texture_dir);
    sc.hard = IsHardClass(cls);
    sc.share = YamlGet<double>(c, "share", where);
    if (!(sc.share > 0)) throw InputError(where, "share must be > 0");
    if (c["scene_file"]) {
      std::filesystem::path f = YamlGet<std::string>(c, "scene_file", where);
      if (f.is_relative()) f = std::filesystem::path(base_dir) / f;
      const bool hard = sc.hard;
      sc.spec = LoadSceneFile(f.string(), texture_dir);
      sc.hard = hard;
      sc.label += std::string(":").append(f.stem().string());
    }
    if (sc.label == "photo" || (sc.label == "clutter" && c["photos"])) {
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
    }
    if (sc.label == "photo") {
      sc.spec.target.texture.kind = TextureSpec::Kind::kPhoto;
      sc.spec.target.texture.file = sc.photos.front();
    }
    if (cls == "clutter") sc.clutter = ParseClutter(c, where);
    if (cls == "real_depth") {
      sc.real_depth = ParseRealDepth(c, where);
      sc.depth_photo = LoadDepthPhoto(*sc.real_depth, texture_dir, sc.spec.head.baseline_m, where);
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
