#include "rig/sim_rig.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>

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

can::AxisConfig DefaultRigAxis() {
  const std::string file = std::string(VERGE_SOURCE_DIR) + "/deploy/axes/vergence.yaml";
  can::AxisConfig axis;
  if (std::filesystem::exists(file)) {
    axis = can::LoadAxisConfig(file);
  } else {
    axis.name = "vergence";
    axis.node_id = 0x13;
    axis.counts_per_degree = 2000;
    axis.min_deg = 0;
    axis.max_deg = 30;
  }
  return WithSimulatorVergenceDynamics(std::move(axis));
}

can::AxisConfig WithSimulatorVergenceDynamics(can::AxisConfig axis) {
  const DriveConfig dyn = DefaultVergenceDrive();
  axis.drive_limits = dyn.limits;
  axis.settling = dyn.settling;
  // The executor's own limits keep set-points fast: profile at the drive's limits.
  axis.profile_velocity_deg_s = dyn.limits.max_velocity;
  axis.profile_acceleration_deg_s2 = dyn.limits.max_accel;
  axis.profile_deceleration_deg_s2 = dyn.limits.max_decel;
  return axis;
}

SimRig::SimRig(const Scenario& scenario, RigConfig config)
    : scenario_(scenario), config_(std::move(config)), head_(), matcher_(config_.fovea) {
  if (scenario_.classes.empty()) throw std::runtime_error("scenario '" + scenario_.name + "' has no classes");
  // The scenario's matcher (Scenario::matcher, a tool's --matcher already applied to it).
  config_.fovea.matcher = scenario_.matcher;
  matcher_ = FovealMatcher(config_.fovea);
  // The scenario's transmission imperfection (docs/SIMULATOR.md "Drive imperfection").
  config_.vergence_axis.settling.backlash_deg = scenario_.drive.backlash_deg;
  config_.vergence_axis.settling.gain_error_sd = scenario_.drive.gain_error_sd;
  head_ = StereoHead(scenario_.classes.front().spec.head);
  loop_ = EventLoop::MakeVirtual();
  hub_ = std::make_unique<can::MemoryBusHub>(*loop_, 1000000, "rig");
  drive_port_ = hub_->Connect();
  master_port_ = hub_->Connect();
  drive_ = std::make_unique<can::DriveEmulator>(*loop_, *drive_port_, config_.vergence_axis, config_.seed);
  can::MasterConfig mc;
  mc.sync_period_s = 0;  // event-driven PDOs are enough in-process; SYNC would only cost events
  master_ = std::make_unique<can::CanOpenMaster>(*loop_, *master_port_, mc);
  axis_ = std::make_unique<can::Cia402Axis>(*master_, config_.vergence_axis);
  if (axis_->Boot() != AxisResult::kOk) throw std::runtime_error("vergence drive did not boot on the in-memory bus");
  if (axis_->Enable(1.0) != AxisResult::kOk) throw std::runtime_error("vergence drive did not enable");
  pool_.resize(scenario_.classes.size());
  for (auto& p : pool_) p.resize(static_cast<size_t>(scenario_.textures_per_class));
  scene_ = PoolScene(0, 0);
  camera_ = std::make_unique<SimStereoCamera>(
      *loop_, scene_, CameraTiming(config_.camera),
      [this](double t_s) {
        HeadPose pose;
        pose.vergence_deg = drive_->model().LoadPosition(t_s);  // the camera is on the load side
        return pose;
      },
      config_.seed ^ 0x5bd1e995ULL);
  executor_ = std::make_unique<BudgetExecutor>(
      *loop_, *camera_, *axis_,
      [this](const cv::Mat& l, const cv::Mat& r) { return matcher_.Match(l, r); }, config_.executor);
}

SimRig::~SimRig() = default;

Scene& SimRig::PoolScene(int class_index, int texture_index) {
  auto& slot = pool_[static_cast<size_t>(class_index)][static_cast<size_t>(texture_index)];
  if (!slot) {
    const ScenarioClass& c = scenario_.classes[static_cast<size_t>(class_index)];
    SceneSpec spec = c.spec;
    if (!c.photos.empty()) spec.target.texture.file = c.photos[static_cast<size_t>(texture_index) % c.photos.size()];
    std::mt19937_64 rng(scenario_.seed * 7919 + static_cast<uint64_t>(class_index) * 104729 + texture_index);
    slot = Instantiate(spec, rng, 1.0);
  }
  return *slot;
}

bool SimRig::MoveVergenceTo(double vergence_deg) {
  if (axis_->MoveTo(vergence_deg, false, 0.1) != AxisResult::kOk) return false;
  return axis_->WaitTargetReached(5.0) == AxisResult::kOk;
}

TrialSetup SimRig::BeginTrial(uint64_t trial_seed) {
  std::mt19937_64 rng(trial_seed);
  TrialSetup t;
  t.class_index = scenario_.DrawClass(rng);
  t.scene_class = scenario_.classes[static_cast<size_t>(t.class_index)].label;
  const int tex = std::uniform_int_distribution<int>(0, scenario_.textures_per_class - 1)(rng);
  t.distance_m = std::uniform_real_distribution<double>(scenario_.distance_min_m, scenario_.distance_max_m)(rng);
  const double err = std::uniform_real_distribution<double>(scenario_.start_error_min_deg, scenario_.start_error_max_deg)(rng);
  const double fixating = head_.VergenceForDistance(t.distance_m);
  double start = fixating - err;
  if (scenario_.start_vergence == StartVergence::kFixation) {
    // Drawn after every other quantity so that the rest of the trial is the same in both modes.
    const double other = std::uniform_real_distribution<double>(scenario_.distance_min_m, scenario_.distance_max_m)(rng);
    start = head_.VergenceForDistance(other);
  }
  const auto& cfg = head_.config();
  // Where on the target the gaze lands (drawn last, like the start above).
  const double fx = scenario_.fixation_spread_deg;
  const double ax = fx > 0 ? std::uniform_real_distribution<double>(-fx, fx)(rng) : 0.0;
  const double ay = fx > 0 ? std::uniform_real_distribution<double>(-fx, fx)(rng) : 0.0;
  // This trial's effective transmission gain error (a property of the trial, like its scene).
  const double gsd = scenario_.drive.gain_error_sd;
  const double gain_error = gsd > 0 ? std::clamp(std::normal_distribution<double>(0, gsd)(rng), -3 * gsd, 3 * gsd) : 0.0;
  t.start_vergence_deg = std::clamp(start, cfg.vergence_min_deg + 0.2, cfg.vergence_max_deg - 0.2);
  if (axis_->fault()) axis_->FaultReset(0.5), axis_->Enable(1.0);
  MoveVergenceTo(t.start_vergence_deg);
  drive_->model().SetTransmissionGain(loop_->Now(), gain_error);  // anchored where the head now is
  t.start_error_deg = fixating - t.start_vergence_deg;  // as commanded (the camera is within the play of it)
  scene_ = PoolScene(t.class_index, tex);
  PlaceTarget(scene_, 1.0, t.distance_m, loop_->Now(), ax, ay);
  camera_->SetScene(scene_);
  return t;
}

BudgetOutcome SimRig::RunBudget(int budget, VergencePolicy& policy, const CycleObserver& observer) {
  const double now = loop_->Now();
  return executor_->Run(budget, policy, now, now, observer);
}

}  // namespace verge
