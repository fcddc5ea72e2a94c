// The in-process rig: the simulated world (scene, rendered cameras, a CiA 402
// drive emulator for the vergence axis) and the vergence component's client
// side (CANopen master and CiA 402 axis client on an in-memory CAN bus, the
// foveal matcher, the budget executor), all on one virtual-clock event loop.
//
// This is the path a real run uses, with the simulator standing in for the
// hardware: frames -> foveal match -> policy -> CiA 402 set-point on the bus
// -> drive emulator -> target reached. Training, evaluation, calibration and
// the scheduler experiments run on it, thousands of trials in seconds.
#pragma once

#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "can/axis_config.h"
#include "can/canopen_master.h"
#include "can/cia402_axis.h"
#include "can/drive_emulator.h"
#include "can/memory_bus.h"
#include "common/event_loop.h"
#include "rig/scenario.h"
#include "sim/camera_timing.h"
#include "sim/sim_camera.h"
#include "vergence/executor.h"
#include "vision/stereo_match.h"

namespace verge {

struct RigConfig {
  FoveaConfig fovea;  // .matcher is set from the scenario (Scenario::matcher) by SimRig
  ExecutorConfig executor;
  CameraTimingConfig camera;
  can::AxisConfig vergence_axis;  // DefaultRigAxis(): deploy/axes/vergence.yaml with the simulator's dynamics
  uint64_t seed = 1;
};

// deploy/axes/vergence.yaml with the drive dynamics of DefaultVergenceDrive()
// (the simulator's Table 1 model). Falls back to built-in values if the file
// is absent (InputError if it is present but bad).
can::AxisConfig DefaultRigAxis();
// `axis` with the drive dynamics of DefaultVergenceDrive() and a motion
// profile at the drive's limits (what DefaultRigAxis() applies to the file);
// sim_head and the vergence component use it for the vergence axis.
can::AxisConfig WithSimulatorVergenceDynamics(can::AxisConfig axis);

struct TrialSetup {
  int class_index = 0;
  std::string scene_class;
  double distance_m = 0.0;
  double start_vergence_deg = 0.0;
  double start_error_deg = 0.0;  // ground truth at the start
};

class SimRig {
 public:
  // Boots and enables the vergence drive; throws std::runtime_error if the
  // CAN stack does not come up.
  SimRig(const Scenario& scenario, RigConfig config);
  ~SimRig();

  // Sets up a trial from `trial_seed` alone (reproducible): draws the scene
  // class, a texture from the class' pool, the distance and the starting
  // error, and moves the vergence axis to the start (untimed).
  TrialSetup BeginTrial(uint64_t trial_seed);
  // Runs a budget with the executor; see BudgetExecutor::Run.
  BudgetOutcome RunBudget(int budget, VergencePolicy& policy, const CycleObserver& observer = nullptr);
  // Ground truth of the last delivered frame (evaluation only).
  std::optional<VergenceTruth> last_truth() const { return camera_->last_truth(); }

  EventLoop& loop() { return *loop_; }
  BudgetExecutor& executor() { return *executor_; }
  SimStereoCamera& camera() { return *camera_; }
  can::Cia402Axis& axis() { return *axis_; }
  can::DriveEmulator& drive() { return *drive_; }
  const FovealMatcher& matcher() const { return matcher_; }
  const StereoHead& head() const { return head_; }
  const Scenario& scenario() const { return scenario_; }
  const Scene& scene() const { return scene_; }
  // Moves the vergence axis to an absolute angle and waits (untimed set-up).
  bool MoveVergenceTo(double vergence_deg);

 private:
  Scene& PoolScene(int class_index, int texture_index);

  Scenario scenario_;
  RigConfig config_;
  StereoHead head_;
  FovealMatcher matcher_;
  std::unique_ptr<EventLoop> loop_;
  std::unique_ptr<can::MemoryBusHub> hub_;
  std::unique_ptr<can::CanBus> drive_port_, master_port_;
  std::unique_ptr<can::DriveEmulator> drive_;
  std::unique_ptr<can::CanOpenMaster> master_;
  std::unique_ptr<can::Cia402Axis> axis_;
  Scene scene_;  // the current trial's scene (the camera renders it)
  std::vector<std::vector<std::optional<Scene>>> pool_;  // [class][texture], made on first use
  std::unique_ptr<SimStereoCamera> camera_;
  std::unique_ptr<BudgetExecutor> executor_;
};

}  // namespace verge
