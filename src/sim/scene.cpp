#include "sim/scene.h"

#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "common/atomic_file.h"
#include "common/data_dir.h"
#include "common/error.h"
#include "common/yaml_util.h"
#include "sim/depth_scene.h"
#include "sim/texture.h"

namespace verge {
namespace {


}  // namespace

Eigen::Matrix3d PlaneRotation(double yaw_deg, double pitch_deg) {
  // Columns: texture x (right), texture y (down), normal (away from the head, +z).
  return (Eigen::AngleAxisd(DegToRad(yaw_deg), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(DegToRad(pitch_deg), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

std::vector<cv::Mat> BuildMips(const cv::Mat& tex) {
  std::vector<cv::Mat> mips;
  cv::Mat level = tex;
  for (;;) {
    cv::Mat padded;
    cv::copyMakeBorder(level, padded, 0, 1, 0, 1, cv::BORDER_REPLICATE);
    mips.push_back(padded);
    if (level.cols < 32 || level.rows < 32 || mips.size() >= 8) break;
    cv::Mat next;
    cv::pyrDown(level, next);
    level = next;
  }
  return mips;
}

Range GetRange(const YAML::Node& node, const std::string& key, const std::string& where, Range fallback) {
  const YAML::Node v = node[key];
  if (!v || v.IsNull()) return fallback;
  try {
    if (v.IsSequence()) {
      if (v.size() != 2) throw InputError(where, "'" + key + "' must be a number or a [min, max] pair");
      Range r{v[0].as<double>(), v[1].as<double>()};
      if (!(std::isfinite(r.lo) && std::isfinite(r.hi)) || r.lo > r.hi)
        throw InputError(where, "'" + key + "' must be [min, max] with min <= max");
      return r;
    }
    const double x = v.as<double>();
    if (!std::isfinite(x)) throw InputError(where, "'" + key + "' must be a finite number");
    return Range{x, x};
  } catch (const YAML::Exception&) {
    throw InputError(where, "'" + key + "' has the wrong type (line " + std::to_string(v.Mark().line + 1) + ")");
  }
}

namespace {

Eigen::Vector3d GetVec3(const YAML::Node& node, const std::string& key, const std::string& where,
                        const Eigen::Vector3d& fallback) {
  const YAML::Node v = node[key];
  if (!v || v.IsNull()) return fallback;
  if (!v.IsSequence() || v.size() != 3) throw InputError(where, "'" + key + "' must be a list [x, y, z]");
  try {
    Eigen::Vector3d out(v[0].as<double>(), v[1].as<double>(), v[2].as<double>());
    if (!out.allFinite()) throw InputError(where, "'" + key + "' must be finite");
    return out;
  } catch (const YAML::Exception&) {
    throw InputError(where, "'" + key + "' must be a list of three numbers");
  }
}

TextureSpec ParseTexture(const YAML::Node& node, const std::string& where) {
  TextureSpec t;
  if (!node || node.IsNull()) return t;
  RejectUnknownKeys(node, {"type", "size_px", "seed", "beta", "sd_grey", "period_px", "file", "contrast", "grey"},
                    where);
  const std::string type = YamlGet<std::string>(node, "type", where, std::string("natural"));
  if (type == "natural") t.kind = TextureSpec::Kind::kNatural;
  else if (type == "periodic") t.kind = TextureSpec::Kind::kPeriodic;
  else if (type == "photo") t.kind = TextureSpec::Kind::kPhoto;
  else if (type == "flat") t.kind = TextureSpec::Kind::kFlat;
  else throw InputError(where, "'type' must be natural, periodic, photo or flat, got '" + type + "'");
  t.size_px = YamlGet<int>(node, "size_px", where, t.size_px);
  t.seed = YamlGet<uint64_t>(node, "seed", where, t.seed);
  t.beta = YamlGet<double>(node, "beta", where, t.beta);
  t.sd_grey = YamlGet<double>(node, "sd_grey", where, t.sd_grey);
  t.period_px = YamlGet<double>(node, "period_px", where, t.period_px);
  t.contrast = YamlGet<double>(node, "contrast", where, t.contrast);
  t.grey = YamlGet<double>(node, "grey", where, t.grey);
  if (t.kind == TextureSpec::Kind::kPhoto) t.file = YamlGet<std::string>(node, "file", where);
  return t;
}

MotionSpec ParseMotion(const YAML::Node& node, const std::string& where) {
  MotionSpec m;
  if (!node || node.IsNull()) return m;
  RejectUnknownKeys(node, {"velocity_m_s", "depth_sway_m", "depth_sway_rel", "sway_period_s"}, where);
  m.velocity_m_s = GetVec3(node, "velocity_m_s", where, m.velocity_m_s);
  m.depth_sway_m = YamlGet<double>(node, "depth_sway_m", where, m.depth_sway_m);
  m.depth_sway_rel = YamlGet<double>(node, "depth_sway_rel", where, m.depth_sway_rel);
  m.sway_period_s = YamlGet<double>(node, "sway_period_s", where, m.sway_period_s);
  return m;
}

void ValidateTexture(const TextureSpec& t, const std::string& where) {
  RequireInRange(t.size_px, 16, 8192, where + ": texture.size_px");
  RequireInRange(t.contrast, 0.0, 4.0, where + ": texture.contrast");
  RequireInRange(t.sd_grey, 0.0, 128.0, where + ": texture.sd_grey");
  RequireInRange(t.beta, 0.0, 4.0, where + ": texture.beta");
  RequireInRange(t.period_px, 2.0, 4096.0, where + ": texture.period_px");
  RequireInRange(t.grey, 0.0, 255.0, where + ": texture.grey");
  if (t.kind == TextureSpec::Kind::kPhoto && t.file.empty()) throw InputError(where, "texture.file is empty");
}

void ValidateMotion(const MotionSpec& m, const std::string& where) {
  RequireInRange(m.velocity_m_s.norm(), 0.0, 10.0, where + ": motion.velocity_m_s (norm)");
  RequireInRange(m.depth_sway_m, 0.0, 5.0, where + ": motion.depth_sway_m");
  RequireInRange(m.depth_sway_rel, 0.0, 0.9, where + ": motion.depth_sway_rel");
  RequireInRange(m.sway_period_s, 0.01, 1e4, where + ": motion.sway_period_s");
}

}  // namespace

const char* ToString(NoiseClass c) {
  switch (c) {
    case NoiseClass::kNatural: return "natural";
    case NoiseClass::kLowContrast: return "low_contrast";
    case NoiseClass::kPeriodic: return "periodic";
    case NoiseClass::kMoving: return "moving";
  }
  return "unknown";
}

// $VERGE_TEXTURE_DIR; else the data folder's textures/ (an installed tree:
// share/verge/textures, copied from the build's data/textures); else the
// build tree's copy (tools/fetch_textures.sh <build>/data/textures).
std::string DefaultTextureDir() {
  if (const char* env = std::getenv("VERGE_TEXTURE_DIR"); env && *env) return env;
  if (std::string installed = DataPath("textures"); std::filesystem::is_directory(installed)) return installed;
#ifdef VERGE_BUILD_TEXTURE_DIR
  return VERGE_BUILD_TEXTURE_DIR;
#else
  return "build/data/textures";
#endif
}

Eigen::Vector3d Plane::CentreAt(double t_s) const {
  if (!motion.moving()) return centre_m;
  Eigen::Vector3d c = centre_m + motion.velocity_m_s * t_s;
  const double amplitude = motion.depth_sway_m + motion.depth_sway_rel * centre_m.z();
  if (amplitude > 0) c.z() += amplitude * std::sin(2 * M_PI * t_s / motion.sway_period_s);
  return c;
}

std::optional<double> Plane::Intersect(const Eigen::Vector3d& o, const Eigen::Vector3d& r, double t_s) const {
  const Eigen::Vector3d n = rotation.col(2);
  const double denom = n.dot(r);
  if (std::abs(denom) < 1e-12) return std::nullopt;
  const Eigen::Vector3d c = CentreAt(t_s);
  const double lambda = n.dot(c - o) / denom;
  if (!(lambda > 0)) return std::nullopt;
  const Eigen::Vector3d q = o + lambda * r - c;
  if (std::abs(q.dot(rotation.col(0))) > 0.5 * width_m || std::abs(q.dot(rotation.col(1))) > 0.5 * height_m)
    return std::nullopt;
  return lambda;
}

std::optional<Eigen::Vector3d> Scene::GazePoint(const HeadPose& pose, double t_s) const {
  if (depth_photo) return DepthPhotoGazePoint(*depth_photo, pose);
  const Eigen::Vector3d dir = StereoHead::GazeDirection(pose);
  std::optional<double> best;
  for (const auto& p : planes) {
    const auto l = p.Intersect(Eigen::Vector3d::Zero(), dir, t_s);
    if (l && (!best || *l < *best)) best = l;
  }
  if (!best) return std::nullopt;
  return Eigen::Vector3d(*best * dir);
}

std::optional<VergenceTruth> Scene::Truth(const StereoHead& head, const HeadPose& pose, double t_s) const {
  const auto p = GazePoint(pose, t_s);
  if (!p) return std::nullopt;
  return CalcVergenceTruth(head, pose, *p);
}

cv::Mat MakeTexture(const TextureSpec& spec, const std::string& texture_dir, uint64_t seed, const std::string& where) {
  cv::Mat tex;
  const cv::Size size(spec.size_px, spec.size_px);
  switch (spec.kind) {
    case TextureSpec::Kind::kNatural: tex = MakeNaturalTexture(size, seed, spec.beta, spec.sd_grey); break;
    case TextureSpec::Kind::kPeriodic: tex = MakePeriodicTexture(size, spec.period_px, seed); break;
    case TextureSpec::Kind::kFlat: tex = cv::Mat(size, CV_8U, cv::Scalar(spec.grey)); break;
    case TextureSpec::Kind::kPhoto: {
      std::filesystem::path p(spec.file);
      if (p.is_relative()) p = std::filesystem::path(texture_dir) / p;
      tex = cv::imread(p.string(), cv::IMREAD_GRAYSCALE);
      if (tex.empty())
        throw InputError(where, "texture file '" + p.string() +
                                    "' is missing or not an image (tools/setup.sh copies the photographs)");
      break;
    }
  }
  if (spec.contrast != 1.0) tex = ReduceContrast(tex, spec.contrast);
  return tex;
}

void ValidateSceneSpec(const SceneSpec& s, const std::string& where) {
  s.head.Validate(where + ": head");
  RequireInRange(s.background_grey, 0, 255, where + ": background_grey");
  RequireInRange(s.sensor.noise_sd_grey, 0, 64, where + ": sensor.noise_sd_grey");
  RequireInRange(s.sensor.gain_left, 0.1, 10, where + ": sensor.gain_left");
  RequireInRange(s.sensor.gain_right, 0.1, 10, where + ": sensor.gain_right");
  RequireInRange(s.sensor.offset_left_grey, -255, 255, where + ": sensor.offset_left_grey");
  RequireInRange(s.sensor.offset_right_grey, -255, 255, where + ": sensor.offset_right_grey");
  const auto& t = s.target;
  if (!(t.distance_m.lo > 0))
    throw InputError(where + ": target.distance_m", fmt::format("must be positive, got {:g}", t.distance_m.lo));
  RequireInRange(t.distance_m.hi, t.distance_m.lo, 1000, where + ": target.distance_m");
  RequireInRange(t.size_deg, 0, 170, where + ": target.size_deg");
  if (t.size_deg == 0) {
    RequireInRange(t.width_m, 1e-3, 1000, where + ": target.width_m");
    RequireInRange(t.height_m, 1e-3, 1000, where + ": target.height_m");
  }
  RequireInRange(t.yaw_deg.lo, -80, 80, where + ": target.yaw_deg");
  RequireInRange(t.yaw_deg.hi, -80, 80, where + ": target.yaw_deg");
  RequireInRange(t.pitch_deg.lo, -80, 80, where + ": target.pitch_deg");
  RequireInRange(t.pitch_deg.hi, -80, 80, where + ": target.pitch_deg");
  ValidateTexture(t.texture, where + ": target");
  ValidateMotion(t.motion, where + ": target");
  for (size_t i = 0; i < s.planes.size(); ++i) {
    const auto& p = s.planes[i];
    const std::string w = where + ": planes[" + std::to_string(i) + "]";
    RequireInRange(p.width_m, 1e-3, 1e4, w + ".width_m");
    RequireInRange(p.height_m, 1e-3, 1e4, w + ".height_m");
    if (!(p.centre_m.z() > 0))
      throw InputError(w + ".centre_m", fmt::format("the plane must be in front of the head (z > 0), got z = {:g}",
                                                    p.centre_m.z()));
    ValidateTexture(p.texture, w);
    ValidateMotion(p.motion, w);
  }
}

// long: one block per key of the scene file (docs/SIMULATOR.md), in its order.
SceneSpec ParseScene(const std::string& yaml_text, const std::string& name, const std::string& texture_dir) {
  const YAML::Node root = ParseYaml(yaml_text, name);
  if (!root.IsMap()) throw InputError(name, "a scene file must be a mapping");
  RejectUnknownKeys(root, {"name", "noise_class", "head", "background_grey", "sensor", "target", "planes"}, name);
  SceneSpec s;
  s.texture_dir = texture_dir;
  s.name = YamlGet<std::string>(root, "name", name, std::filesystem::path(name).stem().string());
  const std::string nc = YamlGet<std::string>(root, "noise_class", name, std::string("natural"));
  if (nc == "natural") s.noise_class = NoiseClass::kNatural;
  else if (nc == "low_contrast") s.noise_class = NoiseClass::kLowContrast;
  else if (nc == "periodic") s.noise_class = NoiseClass::kPeriodic;
  else if (nc == "moving") s.noise_class = NoiseClass::kMoving;
  else throw InputError(name + ": noise_class", "must be natural, low_contrast, periodic or moving, got '" + nc + "'");

  if (const YAML::Node h = root["head"]) {
    const std::string w = name + ": head";
    RejectUnknownKeys(h, {"width_px", "height_px", "focal_px", "cx_px", "cy_px", "baseline_m", "vergence_min_deg",
                          "vergence_max_deg"},
                      w);
    auto& c = s.head.camera;
    c.width_px = YamlGet<int>(h, "width_px", w, c.width_px);
    c.height_px = YamlGet<int>(h, "height_px", w, c.height_px);
    c.cx_px = YamlGet<double>(h, "cx_px", w, 0.5 * (c.width_px - 1));
    c.cy_px = YamlGet<double>(h, "cy_px", w, 0.5 * (c.height_px - 1));
    c.focal_px = YamlGet<double>(h, "focal_px", w, c.focal_px);
    if (!(c.focal_px > 0)) throw InputError(w + ": focal_px", fmt::format("must be positive, got {:g}", c.focal_px));
    s.head.baseline_m = YamlGet<double>(h, "baseline_m", w, s.head.baseline_m);
    if (!(s.head.baseline_m > 0))
      throw InputError(w + ": baseline_m", fmt::format("must be positive, got {:g}", s.head.baseline_m));
    s.head.vergence_min_deg = YamlGet<double>(h, "vergence_min_deg", w, s.head.vergence_min_deg);
    s.head.vergence_max_deg = YamlGet<double>(h, "vergence_max_deg", w, s.head.vergence_max_deg);
  }
  s.background_grey = YamlGet<double>(root, "background_grey", name, s.background_grey);
  if (const YAML::Node n = root["sensor"]) {
    const std::string w = name + ": sensor";
    RejectUnknownKeys(n, {"noise_sd_grey", "gain_left", "gain_right", "offset_left_grey", "offset_right_grey"}, w);
    s.sensor.noise_sd_grey = YamlGet<double>(n, "noise_sd_grey", w, s.sensor.noise_sd_grey);
    s.sensor.gain_left = YamlGet<double>(n, "gain_left", w, s.sensor.gain_left);
    s.sensor.gain_right = YamlGet<double>(n, "gain_right", w, s.sensor.gain_right);
    s.sensor.offset_left_grey = YamlGet<double>(n, "offset_left_grey", w, s.sensor.offset_left_grey);
    s.sensor.offset_right_grey = YamlGet<double>(n, "offset_right_grey", w, s.sensor.offset_right_grey);
  }
  const YAML::Node t = root["target"];
  if (!t) throw InputError(name, "missing required key 'target'");
  {
    const std::string w = name + ": target";
    RejectUnknownKeys(t, {"distance_m", "size_deg", "width_m", "height_m", "yaw_deg", "pitch_deg", "lateral_m",
                          "texture", "motion"},
                      w);
    auto& ts = s.target;
    ts.distance_m = GetRange(t, "distance_m", w, ts.distance_m);
    if (!(ts.distance_m.lo > 0))
      throw InputError(w + ": distance_m", fmt::format("must be positive, got {:g}", ts.distance_m.lo));
    ts.size_deg = YamlGet<double>(t, "size_deg", w, ts.size_deg);
    ts.width_m = YamlGet<double>(t, "width_m", w, ts.width_m);
    ts.height_m = YamlGet<double>(t, "height_m", w, ts.height_m);
    ts.yaw_deg = GetRange(t, "yaw_deg", w, ts.yaw_deg);
    ts.pitch_deg = GetRange(t, "pitch_deg", w, ts.pitch_deg);
    ts.lateral_m = GetRange(t, "lateral_m", w, ts.lateral_m);
    ts.texture = ParseTexture(t["texture"], w + ".texture");
    ts.motion = ParseMotion(t["motion"], w + ".motion");
  }
  if (const YAML::Node ps = root["planes"]) {
    if (!ps.IsSequence()) throw InputError(name + ": planes", "must be a list of planes");
    for (size_t i = 0; i < ps.size(); ++i) {
      const std::string w = name + ": planes[" + std::to_string(i) + "]";
      const YAML::Node p = ps[i];
      RejectUnknownKeys(p, {"name", "centre_m", "width_m", "height_m", "yaw_deg", "pitch_deg", "texture", "motion"}, w);
      PlaneSpec pl;
      pl.name = YamlGet<std::string>(p, "name", w, "plane" + std::to_string(i));
      pl.centre_m = GetVec3(p, "centre_m", w, pl.centre_m);
      pl.width_m = YamlGet<double>(p, "width_m", w, pl.width_m);
      pl.height_m = YamlGet<double>(p, "height_m", w, pl.height_m);
      pl.yaw_deg = YamlGet<double>(p, "yaw_deg", w, pl.yaw_deg);
      pl.pitch_deg = YamlGet<double>(p, "pitch_deg", w, pl.pitch_deg);
      pl.texture = ParseTexture(p["texture"], w + ".texture");
      pl.motion = ParseMotion(p["motion"], w + ".motion");
      s.planes.push_back(pl);
    }
  }
  ValidateSceneSpec(s, name);
  // A photo that cannot be read is bad input of this file: check now, not at render time.
  auto check_photo = [&](const TextureSpec& tx, const std::string& w) {
    if (tx.kind != TextureSpec::Kind::kPhoto) return;
    std::filesystem::path p(tx.file);
    if (p.is_relative()) p = std::filesystem::path(texture_dir) / p;
    if (!std::filesystem::is_regular_file(p))
      throw InputError(w, "texture file '" + p.string() + "' is missing (tools/setup.sh copies the photographs)");
  };
  check_photo(s.target.texture, name + ": target.texture");
  for (size_t i = 0; i < s.planes.size(); ++i)
    check_photo(s.planes[i].texture, name + ": planes[" + std::to_string(i) + "].texture");
  return s;
}

SceneSpec LoadSceneFile(const std::string& path, const std::string& texture_dir) {
  return ParseScene(ReadFile(path), path, texture_dir);
}

SceneSpec DefaultSceneSpec(NoiseClass noise_class) {
  SceneSpec s;
  s.name = std::string("builtin-") + ToString(noise_class);
  s.noise_class = noise_class;
  s.texture_dir = DefaultTextureDir();
  s.sensor.noise_sd_grey = 2.0;
  s.sensor.gain_right = 1.05;
  s.sensor.offset_right_grey = -4.0;
  s.target.distance_m = {0.3, 6.0};
  s.target.size_deg = 40.0;  // covers the fovea's coarsest block (256 px ~ 23 deg) at every distance
  s.target.texture.kind = TextureSpec::Kind::kNatural;
  s.target.texture.size_px = 1024;
  s.target.texture.seed = 0;  // a new texture per instance
  PlaneSpec bg;
  bg.name = "background";
  bg.centre_m = {0, 0, 12};
  bg.width_m = 40;
  bg.height_m = 32;
  bg.texture.kind = TextureSpec::Kind::kNatural;
  bg.texture.size_px = 1024;
  bg.texture.seed = 7;
  switch (noise_class) {
    case NoiseClass::kNatural: break;
    case NoiseClass::kLowContrast:
      s.target.texture.contrast = 0.01;  // ~0.45 grey levels sd, far below the sensor noise (2)
      bg.texture.contrast = 0.01;
      break;
    case NoiseClass::kPeriodic:
      s.target.texture.kind = TextureSpec::Kind::kPeriodic;
      s.target.texture.period_px = 24;
      break;
    case NoiseClass::kMoving:
      // Along the gaze (a vergence system tracks depth): +-8 % of the distance, 3 s period.
      s.target.motion.depth_sway_rel = 0.08;
      s.target.motion.sway_period_s = 3.0;
      break;
  }
  s.planes.push_back(bg);
  return s;
}

Scene EmptyScene(const SceneSpec& spec) {
  Scene sc;
  sc.name = spec.name;
  sc.noise_class = spec.noise_class;
  sc.head = spec.head;
  sc.background_grey = spec.background_grey;
  sc.sensor = spec.sensor;
  return sc;
}

Scene Instantiate(const SceneSpec& spec, std::mt19937_64& rng, std::optional<double> distance_m) {
  Scene sc = EmptyScene(spec);
  const double d = distance_m ? *distance_m : spec.target.distance_m.Draw(rng);
  if (!(d > 0)) throw InputError("target distance", fmt::format("must be positive, got {:g} m", d));
  sc.target_distance_m = d;
  auto seed_of = [&](const TextureSpec& t) { return t.seed != 0 ? t.seed : (rng() | 1); };

  Plane target;
  target.name = "target";
  target.centre_m = Eigen::Vector3d(spec.target.lateral_m.Draw(rng), 0, d);
  target.rotation = PlaneRotation(spec.target.yaw_deg.Draw(rng), spec.target.pitch_deg.Draw(rng));
  if (spec.target.size_deg > 0) {
    target.width_m = target.height_m = 2 * d * std::tan(0.5 * DegToRad(spec.target.size_deg));
  } else {
    target.width_m = spec.target.width_m;
    target.height_m = spec.target.height_m;
  }
  target.mips = BuildMips(MakeTexture(spec.target.texture, spec.texture_dir, seed_of(spec.target.texture),
                                      spec.name + ": target.texture"));
  target.motion = spec.target.motion;
  sc.planes.push_back(std::move(target));
  sc.target_index = 0;
  for (size_t i = 0; i < spec.planes.size(); ++i) {
    const auto& ps = spec.planes[i];
    Plane p;
    p.name = ps.name;
    p.centre_m = ps.centre_m;
    p.rotation = PlaneRotation(ps.yaw_deg, ps.pitch_deg);
    p.width_m = ps.width_m;
    p.height_m = ps.height_m;
    p.mips = BuildMips(
        MakeTexture(ps.texture, spec.texture_dir, seed_of(ps.texture), spec.name + ": planes[" + std::to_string(i) + "].texture"));
    p.motion = ps.motion;
    sc.planes.push_back(std::move(p));
  }
  return sc;
}

}  // namespace verge
