#include "sim_head/sim_head_app.h"

#include <cstring>
#include <filesystem>

#include <opencv2/imgproc.hpp>

#include "common/error.h"
#include "common/log.h"
#include "common/yaml_util.h"
#include "rig/sim_rig.h"

namespace verge::sim_head {
namespace fs = std::filesystem;

void ValidateSimHeadConfig(const SimHeadConfig& c, const std::string& where) {
  RequireInRange(c.time_scale, 0.01, 1000.0, where + ": time_scale");
  RequireInRange(c.dds.domain_id, 0, 232, where + ": domain");
  RequireInRange(c.camera.frame_period_s, 1.0 / 240.0, 1.0, where + ": frame_rate_hz (as a period)");
  RequireInRange(c.camera.exposure_s, 0.0, c.camera.frame_period_s, where + ": camera.exposure_s");
  RequireInRange(c.camera.pipeline_latency_s, 0.0, 1.0, where + ": camera.pipeline_latency_s");
  RequireInRange(c.camera.delivery_jitter_s, 0.0, 0.5, where + ": camera.delivery_jitter_s");
  RequireInRange(c.change_scene_every_s, 0.0, 1e6, where + ": change_scene_every_s");
  if (c.scene.empty() == c.scenario.empty()) throw InputError(where, "give exactly one of 'scene' and 'scenario'");
  if (c.distance_min_m != 0.0 || c.distance_max_m != 0.0) {
    RequireInRange(c.distance_min_m, 0.1, 100.0, where + ": distance_m[0]");
    RequireInRange(c.distance_max_m, c.distance_min_m, 100.0, where + ": distance_m[1]");
  }
  if (c.axes.empty()) throw InputError(where, "'axes' lists no axis file");
}

// `vergence_dynamics`: "simulator" (the emulated vergence drive moves as the
// simulator's model, WithSimulatorVergenceDynamics) or "file" (the axis
// file's drive: section). True for "simulator".
static bool ParseVergenceDynamics(const std::string& value, const std::string& where) {
  if (value != "simulator" && value != "file") {
    throw InputError(where, "vergence_dynamics must be 'simulator' or 'file', not '" + value + "'");
  }
  return value == "simulator";
}

SimHeadConfig LoadSimHeadConfig(const std::string& path) {
  const YAML::Node root = LoadYamlFile(path);
  const std::string dir = fs::path(path).parent_path().string();
  RejectUnknownKeys(root, {"bus", "time_scale", "domain", "qos_profile", "axes", "vergence_dynamics", "scene", "scenario",
                           "change_scene_every_s", "distance_m", "frame_rate_hz", "camera", "seed", "log_level"},
                    path);
  SimHeadConfig c;
  c.bus = YamlGet<std::string>(root, "bus", path, c.bus);
  c.time_scale = YamlGet<double>(root, "time_scale", path, 1.0);
  dds::ReadDdsKeys(root, path, c.dds);
  c.axes = YamlPathList(root, "axes", path, dir);
  c.vergence_simulator_dynamics = ParseVergenceDynamics(YamlGet<std::string>(root, "vergence_dynamics", path, std::string("simulator")), path);
  c.scene = ResolvePath(dir, YamlGet<std::string>(root, "scene", path, std::string()));
  c.scenario = ResolvePath(dir, YamlGet<std::string>(root, "scenario", path, std::string()));
  c.change_scene_every_s = YamlGet<double>(root, "change_scene_every_s", path, 0.0);
  if (const auto d = root["distance_m"]) {
    if (!d.IsSequence() || d.size() != 2) throw InputError(path, "distance_m must be [min, max]");
    c.distance_min_m = d[0].as<double>();
    c.distance_max_m = d[1].as<double>();
  }
  const double rate = YamlGet<double>(root, "frame_rate_hz", path, 30.0);
  RequireInRange(rate, 1.0, 240.0, path + ": frame_rate_hz");
  c.camera.frame_period_s = 1.0 / rate;
  if (const auto cam = root["camera"]) {
    RejectUnknownKeys(cam, {"exposure_s", "pipeline_latency_s", "delivery_jitter_s"}, path + ": camera");
    c.camera.exposure_s = YamlGet<double>(cam, "exposure_s", path + ": camera", c.camera.exposure_s);
    c.camera.pipeline_latency_s = YamlGet<double>(cam, "pipeline_latency_s", path + ": camera", c.camera.pipeline_latency_s);
    c.camera.delivery_jitter_s = YamlGet<double>(cam, "delivery_jitter_s", path + ": camera", c.camera.delivery_jitter_s);
  }
  c.seed = YamlGet<uint64_t>(root, "seed", path, 1);
  c.log_level = YamlGet<std::string>(root, "log_level", path, std::string());
  return c;
}

SimHeadApp::SimHeadApp(SimHeadConfig config)
    : config_(std::move(config)), timing_(config_.camera), rng_(config_.seed) {
  static auto log = log::Get("sim_head");
  ValidateSimHeadConfig(config_, "sim_head configuration");
  loop_ = EventLoop::MakeReal(config_.time_scale);
  clock_.emplace(*loop_);

  // The world: scene (or scenario) first, so that a bad file fails before any bus exists.
  if (!config_.scenario.empty()) {
    scenario_ = LoadScenario(config_.scenario, DefaultTextureDir());
    if (scenario_->classes.empty()) throw InputError(config_.scenario, "the scenario has no classes");
    head_ = std::make_unique<StereoHead>(scenario_->classes.front().spec.head);
  } else {
    scene_spec_ = LoadSceneFile(config_.scene, DefaultTextureDir());
    head_ = std::make_unique<StereoHead>(scene_spec_->head);
  }
  renderer_ = std::make_unique<StereoRenderer>(*head_, config_.seed ^ 0x5bd1e995ULL);
  NextScene();

  // The drives: one emulator per axis on an in-memory bus, bridged to the transport.
  hub_ = std::make_unique<can::MemoryBusHub>(*loop_, 1000000, "head");
  for (const std::string& file : config_.axes) {
    can::EmulatedAxis axis = can::LoadEmulatedAxis(file);
    axis.axis = can::ScaleHeartbeats(std::move(axis.axis), config_.time_scale);
    if (axis.axis.name == "vergence" && config_.vergence_simulator_dynamics) {
      axis = WithSimulatorVergenceDynamics(std::move(axis));
    }
    drive_ports_.push_back(hub_->Connect());
    drives_.push_back(std::make_unique<can::DriveEmulator>(*loop_, *drive_ports_.back(), axis,
                                                           config_.seed + drives_.size()));
    const std::string& name = axis.axis.name;
    if (name == "pan") pan_ = drives_.back().get();
    if (name == "tilt") tilt_ = drives_.back().get();
    if (name == "vergence") vergence_ = drives_.back().get();
    log->info("drive axis={} node=0x{:02x} file={}", name, axis.axis.node_id, file);
  }
  if (!vergence_) throw InputError("axes", "no axis named 'vergence' among the axis files");
  if (scenario_ && (pan_ || tilt_)) {
    for (const auto& c : scenario_->classes) {
      if (c.depth_photo)
        throw InputError(config_.scenario, "class '" + c.label +
                                               "' (a photo pair) is rendered exactly only at pan = tilt = 0, and the "
                                               "head has pan/tilt axes: remove the class or the axes");
    }
  }
  bridge_port_ = hub_->Connect();
  transport_ = can::MakeBus(*loop_, config_.bus);
  bridge_ = std::make_unique<can::BusBridge>(*bridge_port_, *transport_);

  if (config_.publish_frames) {
    participant_ = std::make_unique<dds::Participant>(dds::ParticipantOptionsFor(config_.dds, "sim_head"));
    frames_ = std::make_unique<dds::Writer<dds::msg::StereoFrame>>(*participant_);
  }
  log->info("up bus={} {} time_scale={} frame_period_s={:.4f} frames={}", transport_->name(), dds::Describe(config_.dds),
            config_.time_scale, config_.camera.frame_period_s, config_.publish_frames ? "on" : "off");
}

void SimHeadApp::StopCamera() {
  {
    std::lock_guard lock(camera_mutex_);
    camera_stop_ = true;
  }
  camera_wake_.notify_one();
  if (camera_thread_.joinable()) camera_thread_.join();
}

SimHeadApp::~SimHeadApp() {
  StopCamera();
  // Reverse order of creation: DDS first, then the bus bridge, the drives.
  frames_.reset();
  participant_.reset();
  bridge_.reset();
  transport_.reset();
  bridge_port_.reset();
  drives_.clear();
  drive_ports_.clear();
  hub_.reset();
}

void SimHeadApp::NextScene() {
  static auto log = log::Get("sim_head");
  SceneSpec spec;
  std::optional<double> distance;
  if (scenario_) {
    const int c = scenario_->DrawClass(rng_);
    const ScenarioClass& cls = scenario_->classes[static_cast<size_t>(c)];
    // Scenes with depth: drawn whole (the distance is the first surface on the gaze axis).
    if (cls.clutter || cls.depth_photo) {
      scene_ = std::make_shared<const Scene>(
          cls.clutter ? DrawClutterScene(MakeClutterTextures(cls.spec, *cls.clutter, cls.photos, int(rng_() % 1024), rng_),
                                         *cls.clutter, rng_)
                      : DrawRealDepthScene(cls.spec, cls.depth_photo, *cls.real_depth, rng_));
      ++scene_changes_;
      log->info("scene name={} class={} target_distance_m={:.3f} change={}", scene_->name, cls.label,
                scene_->target_distance_m, scene_changes_);
      return;
    }
    spec = cls.spec;
    const auto& photos = scenario_->classes[static_cast<size_t>(c)].photos;
    if (!photos.empty()) spec.target.texture.file = photos[rng_() % photos.size()];
    distance = scenario_->DrawDistance(rng_);
  } else {
    spec = *scene_spec_;
  }
  if (config_.distance_max_m > 0) {
    distance = std::uniform_real_distribution<double>(config_.distance_min_m, config_.distance_max_m)(rng_);
  }
  scene_ = std::make_shared<const Scene>(Instantiate(spec, rng_, distance));
  ++scene_changes_;
  log->info("scene name={} class={} target_distance_m={:.3f} change={}", scene_->name, ToString(scene_->noise_class),
            scene_->target_distance_m, scene_changes_);
}

void SimHeadApp::ScheduleFrame(int64_t frame) {
  loop_->CallAt(timing_.MidExposureS(frame), [this, frame] { ExposeFrame(frame); });
}

// On the loop thread at mid-exposure: the pose of the head now, handed to
// the camera thread (or the frame dropped while the previous one renders).
void SimHeadApp::ExposeFrame(int64_t frame) {
  RenderJob job;
  job.frame = frame;
  job.mid_s = timing_.MidExposureS(frame);
  job.pose.vergence_deg = vergence_->model().Position(job.mid_s);
  if (pan_) job.pose.pan_deg = pan_->model().Position(job.mid_s);
  if (tilt_) job.pose.tilt_deg = tilt_->model().Position(job.mid_s);
  job.scene = scene_;
  {
    std::lock_guard lock(camera_mutex_);
    if (camera_busy_ || camera_job_) {
      ++skipped_;
    } else {
      camera_job_ = std::move(job);
      camera_wake_.notify_one();
    }
  }
  // The next frame; frames whose exposure already passed (an overloaded host) are skipped.
  int64_t next = frame + 1;
  const int64_t first_future = timing_.FirstFrameStartingAtOrAfter(loop_->Now());
  if (first_future > next) {
    skipped_ += static_cast<uint64_t>(first_future - next);
    next = first_future;
  }
  ScheduleFrame(next);
}

void SimHeadApp::CameraThread() {
  for (;;) {
    RenderJob job;
    {
      std::unique_lock lock(camera_mutex_);
      camera_wake_.wait(lock, [this] { return camera_stop_ || camera_job_.has_value(); });
      if (camera_stop_) return;
      job = std::move(*camera_job_);
      camera_job_.reset();
      camera_busy_ = true;
    }
    // Fresh images every frame: the previous pair may still wait for its publication.
    cv::Mat left, right;
    renderer_->Render(*job.scene, job.pose, job.mid_s, &left, &right);
    if (left.cols != static_cast<int>(dds::msg::kFrameWidth) || left.rows != static_cast<int>(dds::msg::kFrameHeight)) {
      const cv::Size size(dds::msg::kFrameWidth, dds::msg::kFrameHeight);
      cv::resize(left, left, size, 0, 0, cv::INTER_AREA);
      cv::resize(right, right, size, 0, 0, cv::INTER_AREA);
    }
    // The pair reaches the host after the pipeline latency (camera timing
    // model); a render slower than that publishes as soon as it is done.
    const int64_t frame = job.frame;
    const double mid_s = job.mid_s;
    // Moved, not copied: the pair then lives on the loop thread only (its
    // buffers were freed by this thread's last reference after the loop had
    // read them, ordered only by OpenCV's refcount atomics; docs/RELIABILITY.md).
    loop_->Post([this, frame, mid_s, left = std::move(left), right = std::move(right)] {
      loop_->CallAt(timing_.ReadyS(frame), [this, frame, mid_s, left, right] { PublishFrame(frame, mid_s, left, right); });
    });
    std::lock_guard lock(camera_mutex_);
    camera_busy_ = false;
  }
}

void SimHeadApp::PublishFrame(int64_t frame, double mid_s, const cv::Mat& left, const cv::Mat& right) {
  const double exposure_unix = clock_->ToUnix(mid_s);
  const bool ok = frames_->WriteLoaned([&](dds::msg::StereoFrame& f) {
    f.sequence_number(static_cast<uint64_t>(frame));
    f.left_exposure_unix_s(exposure_unix);
    f.right_exposure_unix_s(exposure_unix);
    f.width(dds::msg::kFrameWidth);
    f.height(dds::msg::kFrameHeight);
    for (int y = 0; y < left.rows; ++y) {
      std::memcpy(f.left().data() + static_cast<size_t>(y) * left.cols, left.ptr(y), static_cast<size_t>(left.cols));
      std::memcpy(f.right().data() + static_cast<size_t>(y) * right.cols, right.ptr(y), static_cast<size_t>(right.cols));
    }
  });
  if (ok) ++published_;
}

int SimHeadApp::Run() {
  static auto log = log::Get("sim_head");
  SignalWatch signals(*loop_, [this](int signo) {
    if (signo == SIGUSR1) {
      NextScene();
    } else {
      log::Get("sim_head")->info("signal={} stopping", signo);
      stop_ = true;
    }
  });
  if (frames_) {
    camera_thread_ = std::thread([this] { CameraThread(); });
    ScheduleFrame(timing_.FirstFrameStartingAtOrAfter(loop_->Now()));
  }
  double next_change = config_.change_scene_every_s > 0 ? loop_->Now() + config_.change_scene_every_s : EventLoop::kForever;
  while (!stop_) {
    loop_->RunUntil([this] { return stop_.load(); }, std::min(next_change, loop_->Now() + 0.5 * config_.time_scale));
    if (loop_->Now() >= next_change) {
      NextScene();
      next_change += config_.change_scene_every_s;
    }
  }
  StopCamera();
  // Clean stop: the drives decelerate and disable (as on a lost controller).
  for (auto& d : drives_) d->PowerOff();
  log->info("stopped frames_published={} frames_skipped={} scene_changes={}", published_, skipped_, scene_changes_);
  return kExitOk;
}

}  // namespace verge::sim_head
