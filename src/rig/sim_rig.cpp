#include "rig/sim_rig.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "common/data_dir.h"
#include "common/error.h"
#include "common/log.h"
#include "sim/drive_model.h"

namespace verge {
namespace {

// Moves the target plane of `scene` (drawn at distance d0) to distance d,
// keeping its angular size, and so that a moving target is at its drawn
// place at clock time t_s.
// The fixated point of the target is (ax, ay) degrees off its centre: the
// plane is shifted within itself by -d tan(a).
void PlaceTarget(Scene& scene, double d0, double d, double t_s, double ax_deg = 0.0, double ay_deg = 0.0) {
  Plane& target = scene.planes[static_cast<size_t>(scene.target_index)];
  const double k = d / d0;
  target.centre_m *= k;
  target.width_m *= k;
  target.height_m *= k;
  target.centre_m -= target.rotation.col(0) * (d * std::tan(ax_deg * M_PI / 180.0)) +
                     target.rotation.col(1) * (d * std::tan(ay_deg * M_PI / 180.0));
  if (target.motion.moving()) target.centre_m -= target.motion.velocity_m_s * t_s;
  scene.target_distance_m = d;
}

}  // namespace

can::EmulatedAxis DefaultRigAxis() {
  // The head's own axis file, never values made up here: a missing data
  // folder is an error that says where it was looked for.
  const std::string file = DataPath("axes/vergence.yaml");
  if (!std::filesystem::exists(file)) {
    throw InputError(file, "the vergence axis file of the simulated head is missing (set VERGE_DATA_DIR to the "
                           "folder holding axes/, config/, qos/)");
  }
  return WithSimulatorVergenceDynamics(can::LoadEmulatedAxis(file));
}

can::EmulatedAxis WithSimulatorVergenceDynamics(can::EmulatedAxis axis) {
  const DriveConfig dyn = DefaultVergenceDrive();
  axis.drive.limits = dyn.limits;
  axis.drive.settling = dyn.settling;
  // The executor's own limits keep set-points fast: profile at the drive's limits.
  axis.axis.profile_velocity_deg_s = dyn.limits.max_velocity;
  axis.axis.profile_acceleration_deg_s2 = dyn.limits.max_accel;
  axis.axis.profile_deceleration_deg_s2 = dyn.limits.max_decel;
  return axis;
}

ScenePool::ScenePool(const Scenario& scenario) : scenario_(scenario) {
  const size_t n = scenario_.classes.size() * static_cast<size_t>(scenario_.textures_per_class);
  slots_.reserve(n);
  for (size_t i = 0; i < n; ++i) slots_.push_back(std::make_unique<Slot>());
}

const Scene& ScenePool::Get(int class_index, int texture_index) {
  Slot& slot = *slots_[static_cast<size_t>(class_index) * static_cast<size_t>(scenario_.textures_per_class) +
                       static_cast<size_t>(texture_index)];
  std::call_once(slot.made, [&] {
    const ScenarioClass& c = scenario_.classes[static_cast<size_t>(class_index)];
    SceneSpec spec = c.spec;
    if (!c.photos.empty()) spec.target.texture.file = c.photos[static_cast<size_t>(texture_index) % c.photos.size()];
    std::mt19937_64 rng(scenario_.seed * 7919 + static_cast<uint64_t>(class_index) * 104729 + texture_index);
    if (c.clutter) {
      slot.scene = MakeClutterTextures(spec, *c.clutter, c.photos, texture_index, rng);  // geometry: per trial
    } else if (c.depth_photo) {
      slot.scene = DrawRealDepthScene(spec, c.depth_photo, *c.real_depth, rng);  // the view: redrawn per trial
    } else {
      slot.scene = Instantiate(spec, rng, 1.0);
    }
  });
  return *slot.scene;
}

SimRig::SimRig(const Scenario& scenario, RigConfig config, std::shared_ptr<ScenePool> pool)
    : scenario_(scenario), config_(std::move(config)), head_(), matcher_(config_.fovea), pool_(std::move(pool)) {
  if (scenario_.classes.empty()) throw std::runtime_error("scenario '" + scenario_.name + "' has no classes");
  // The scenario's matcher (Scenario::matcher, a tool's --matcher already applied to it).
  config_.fovea.matcher = scenario_.matcher;
  matcher_ = FovealMatcher(config_.fovea);
  // The scenario's transmission imperfection (docs/SIMULATOR.md "Drive imperfection").
  config_.vergence_axis.drive.settling.backlash_deg = scenario_.drive.backlash_deg;
  config_.vergence_axis.drive.settling.gain_error_sd = scenario_.drive.gain_error_sd;
  head_ = StereoHead(scenario_.classes.front().spec.head);
  if (!pool_) pool_ = std::make_shared<ScenePool>(scenario_);
  scene_ = pool_->Get(0, 0);
  // Until the first BeginTrial: a world from the rig's own seed.
  world_ = MakeWorld(config_.seed, config_.camera, config_.seed ^ 0x5bd1e995ULL);
}

SimRig::~SimRig() = default;

std::unique_ptr<SimRig::World> SimRig::MakeWorld(uint64_t drive_seed, const CameraTimingConfig& timing,
                                                 uint64_t noise_seed) {
  auto w = std::make_unique<World>();
  w->loop = EventLoop::MakeVirtual();
  w->hub = std::make_unique<can::MemoryBusHub>(*w->loop, 1000000, "rig");
  w->drive_port = w->hub->Connect();
  w->master_port = w->hub->Connect();
  w->drive = std::make_unique<can::DriveEmulator>(*w->loop, *w->drive_port, config_.vergence_axis, drive_seed);
  can::MasterConfig mc;
  mc.sync_period_s = 0;  // event-driven PDOs are enough in-process; SYNC would only cost events
  w->master = std::make_unique<can::CanOpenMaster>(*w->loop, *w->master_port, mc);
  w->axis = std::make_unique<can::Cia402Axis>(*w->master, config_.vergence_axis.axis);
  if (w->axis->Boot() != AxisResult::kOk) throw std::runtime_error("vergence drive did not boot on the in-memory bus");
  if (w->axis->Enable(1.0) != AxisResult::kOk) throw std::runtime_error("vergence drive did not enable");
  can::DriveEmulator* drive = w->drive.get();
  w->camera = std::make_unique<SimStereoCamera>(
      *w->loop, scene_, CameraTiming(timing),
      [drive](double t_s) {
        HeadPose pose;
        pose.vergence_deg = drive->model().LoadPosition(t_s);  // the camera is on the load side
        return pose;
      },
      noise_seed);
  w->executor = std::make_unique<BudgetExecutor>(
      *w->loop, *w->camera, *w->axis, [this](const cv::Mat& l, const cv::Mat& r) { return matcher_.Match(l, r); },
      config_.executor);
  return w;
}

bool SimRig::MoveVergenceTo(double vergence_deg) {
  can::Cia402Axis& axis = *world_->axis;
  if (axis.MoveTo(vergence_deg, false, 0.1) != AxisResult::kOk) return false;
  return axis.WaitTargetReached(5.0) == AxisResult::kOk;
}

TrialSetup SimRig::BeginTrial(uint64_t trial_seed) {
  std::mt19937_64 rng(trial_seed);
  TrialSetup t;
  t.class_index = scenario_.DrawClass(rng);
  const ScenarioClass& cls = scenario_.classes[static_cast<size_t>(t.class_index)];
  t.scene_class = cls.label;
  t.texture_index = std::uniform_int_distribution<int>(0, scenario_.textures_per_class - 1)(rng);
  if (!cls.photos.empty()) t.photo = cls.photos[static_cast<size_t>(t.texture_index) % cls.photos.size()];
  t.distance_m = scenario_.DrawDistance(rng);
  const double err = scenario_.DrawStartError(rng);
  // Scenes with depth: the geometry (clutter) or the photo's view (real_depth) is drawn per trial from
  // its own stream of the trial seed, and the distance is that of the first surface on the gaze axis.
  const bool depth_class = cls.clutter || cls.depth_photo;
  if (depth_class) {
    std::mt19937_64 geometry(trial_seed ^ 0x6a09e667f3bcc909ULL);
    scene_ = cls.clutter ? DrawClutterScene(pool_->Get(t.class_index, t.texture_index), *cls.clutter, geometry)
                         : DrawRealDepthScene(cls.spec, cls.depth_photo, *cls.real_depth, geometry);
    const auto gaze = scene_.GazePoint(HeadPose{});
    if (!gaze) throw std::runtime_error("scene class '" + cls.label + "': the gaze axis meets no surface");
    t.distance_m = gaze->norm();
  }
  const double fixating = head_.VergenceForDistance(t.distance_m);
  double start = fixating - err;
  if (scenario_.start_vergence == StartVergence::kFixation) {
    // Drawn after every other quantity so that the rest of the trial is the same in both modes.
    start = head_.VergenceForDistance(scenario_.DrawDistance(rng));
  }
  const auto& cfg = head_.config();
  // Where on the target the gaze lands (drawn last, like the start above).
  const double fx = scenario_.fixation_spread_deg;
  const double ax = fx > 0 ? std::uniform_real_distribution<double>(-fx, fx)(rng) : 0.0;
  const double ay = fx > 0 ? std::uniform_real_distribution<double>(-fx, fx)(rng) : 0.0;
  // This trial's effective transmission gain error (a property of the trial, like its scene).
  const double gsd = scenario_.drive.gain_error_sd;
  const double gain_error = gsd > 0 ? std::clamp(std::normal_distribution<double>(0, gsd)(rng), -3 * gsd, 3 * gsd) : 0.0;
  // The state of the machinery, from the same seed: the side the head comes
  // from (which side of the backlash the load rests on), the frame clock's
  // phase, and the seeds of the drive's, the camera's and the noise's draws.
  const bool from_above = std::bernoulli_distribution(0.5)(rng);
  CameraTimingConfig timing = config_.camera;
  timing.phase_s += std::uniform_real_distribution<double>(0, timing.frame_period_s)(rng);
  const uint64_t drive_seed = rng(), noise_seed = rng();
  timing.seed = rng();

  t.start_vergence_deg = std::clamp(start, cfg.vergence_min_deg + 0.2, cfg.vergence_max_deg - 0.2);
  t.start_error_deg = fixating - t.start_vergence_deg;  // as commanded (the camera is within the play of it)
  world_.reset();  // the previous trial's world is gone before this one boots
  world_ = MakeWorld(drive_seed, timing, noise_seed);
  double approach = t.start_vergence_deg + (from_above ? kApproachDeg : -kApproachDeg);
  if (approach > cfg.vergence_max_deg || approach < cfg.vergence_min_deg) {
    approach = t.start_vergence_deg + (from_above ? -kApproachDeg : kApproachDeg);
  }
  MoveVergenceTo(approach);
  MoveVergenceTo(t.start_vergence_deg);
  EventLoop& loop = *world_->loop;
  world_->drive->model().SetTransmissionGain(loop.Now(), gain_error);  // anchored where the head now is
  if (!depth_class) {
    scene_ = pool_->Get(t.class_index, t.texture_index);
    PlaceTarget(scene_, 1.0, t.distance_m, loop.Now(), ax, ay);
  }
  world_->camera->SetScene(scene_);
  return t;
}

BudgetOutcome SimRig::RunBudget(int budget, VergencePolicy& policy, const CycleObserver& observer) {
  const double now = world_->loop->Now();
  return world_->executor->Run(budget, policy, now, now, observer);
}

}  // namespace verge
