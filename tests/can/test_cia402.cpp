// The CiA 402 axis client against the drive emulator on the in-memory bus
// (virtual clock): boot, the state machine, profile position moves and the
// set-point handshake, quick stop, halt, limits, homing, heartbeat loss, EMCY
// and malformed traffic.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <random>

#include "can/axis_config.h"
#include "can/canopen_master.h"
#include "can/cia402_axis.h"
#include "emulator/drive_emulator.h"
#include "can/memory_bus.h"
#include "common/error.h"

namespace verge::can {
namespace {

using cia402::State;

EmulatedAxis Pan() { return LoadEmulatedAxis(std::string(VERGE_SOURCE_DIR) + "/deploy/axes/pan.yaml"); }

struct Rig {
  std::unique_ptr<EventLoop> loop = EventLoop::MakeVirtual();
  MemoryBusHub hub{*loop};
  std::unique_ptr<CanBus> master_bus = hub.Connect();
  std::unique_ptr<CanBus> drive_bus = hub.Connect();
  std::unique_ptr<CanBus> sniffer = hub.Connect();
  AxisConfig cfg;
  CanOpenMaster master;
  DriveEmulator drive;
  Cia402Axis axis;
  std::vector<CanFrame> seen;

  explicit Rig(EmulatedAxis c = Pan())
      : cfg(c.axis), master(*loop, *master_bus), drive(*loop, *drive_bus, c, 7), axis(master, cfg) {
    sniffer->OnFrame([this](const CanFrame& f) { seen.push_back(f); });
  }
  // Writes a controlword by SDO and returns the state the drive reports.
  State Cw(uint16_t cw) {
    EXPECT_TRUE(axis.sdo().WriteU16(0x6040, 0, cw).ok());
    return drive.state();
  }
};

TEST(AxisConfig, LoadsDeployedAxes) {
  auto axes = LoadAxisConfigs(std::string(VERGE_SOURCE_DIR) + "/deploy/axes");
  ASSERT_EQ(axes.size(), 3u);
  EXPECT_EQ(axes[0].name, "pan");
  EXPECT_EQ(axes[0].node_id, 0x11);
  EXPECT_EQ(axes[2].name, "vergence");
  EXPECT_EQ(axes[2].ToCounts(1.5), 3000);
}

TEST(AxisConfig, BadInputNamesFileAndKey) {
  auto expect_error = [](const std::string& yaml, const std::string& fragment) {
    try {
      ParseAxisConfig(yaml, "bad.yaml");
      ADD_FAILURE() << "accepted: " << yaml;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  const std::string base = "axis: a\ncounts_per_degree: 100\nlimits_deg: [-1, 1]\n";
  expect_error(base + "node_id: 200\n", "node_id");
  expect_error(base + "node_id: 1\nnodeid: 2\n", "unknown key 'nodeid'");
  expect_error("axis: a\nnode_id: 1\ncounts_per_degree: 100\nlimits_deg: [2, 1]\n", "limits_deg");
  expect_error(base + "node_id: 1\non_controller_loss: {quick_stop_option: 3}\n", "quick_stop_option");
  expect_error(base + "node_id: 1\nstart: somewhere\n", "start");
  expect_error("axis: [\n", "not valid YAML");
}

TEST(Cia402, BootEnableMoveReached) {
  Rig r;
  ASSERT_EQ(r.axis.Boot(), AxisResult::kOk) << r.axis.fault()->message;
  EXPECT_EQ(r.drive.nmt_state(), co::NmtState::kOperational);
  // The boot wrote the axis file's values.
  EXPECT_EQ(r.drive.od().GetUnsigned(0x1017, 0), 100u);
  EXPECT_EQ(r.drive.od().GetUnsigned(0x1016, 1), (1u << 16) | 300u);
  EXPECT_EQ(r.drive.od().GetSigned(0x607D, 1), -90000);
  EXPECT_EQ(r.drive.od().GetUnsigned(0x6081, 0), 90000u);
  ASSERT_EQ(r.axis.Enable(1.0), AxisResult::kOk);
  EXPECT_EQ(r.drive.state(), State::kOperationEnabled);
  bool called = false;
  r.axis.OnTargetReached([&] { called = true; });
  ASSERT_EQ(r.axis.MoveTo(30.0, false, 0.5), AxisResult::kOk);
  EXPECT_FALSE(r.axis.target_reached());
  ASSERT_EQ(r.axis.WaitTargetReached(2.0), AxisResult::kOk);
  EXPECT_TRUE(called);
  EXPECT_NEAR(r.axis.actual_position_deg(), 30.0, 0.01);
  EXPECT_NEAR(r.drive.position_deg(), 30.0, 0.01);
  ASSERT_EQ(r.axis.MoveTo(-5.0, true, 0.5), AxisResult::kOk);
  ASSERT_EQ(r.axis.WaitTargetReached(2.0), AxisResult::kOk);
  EXPECT_NEAR(r.axis.actual_position_deg(), 25.0, 0.01);
  EXPECT_FALSE(r.axis.fault());
  ASSERT_EQ(r.axis.Disable(1.0), AxisResult::kOk);
  EXPECT_EQ(r.drive.state(), State::kReadyToSwitchOn);
}

TEST(Cia402, ThousandsOfMovesInSeconds) {
  Rig r;
  ASSERT_EQ(r.axis.Enable(3.0), AxisResult::kOk);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-80, 80);
  const int kMoves = 2000;
  for (int i = 0; i < kMoves; ++i) {
    const double a = angle(rng);
    ASSERT_EQ(r.axis.MoveTo(a, false, 0.5), AxisResult::kOk) << i;
    ASSERT_EQ(r.axis.WaitTargetReached(5.0), AxisResult::kOk) << i;
    ASSERT_NEAR(r.drive.position_deg(), a, 0.002) << i;
  }
  EXPECT_EQ(r.drive.counters().setpoints, static_cast<uint64_t>(kMoves));
  EXPECT_EQ(r.master.counters().malformed, 0u);
  EXPECT_GT(r.loop->Now(), 100.0);  // minutes of virtual time
}

TEST(Cia402, NodeThatDoesNotBootIsReportedById) {
  Rig r;
  r.drive.PowerOff();
  const double t0 = r.loop->Now();
  EXPECT_EQ(r.axis.Boot(), AxisResult::kTimeout);
  ASSERT_TRUE(r.axis.fault());
  EXPECT_NE(r.axis.fault()->message.find("node 17 (0x11, pan)"), std::string::npos) << r.axis.fault()->message;
  EXPECT_NE(r.axis.fault()->message.find("no boot-up"), std::string::npos);
  EXPECT_NEAR(r.loop->Now() - t0, 2.0, 0.01);
  EXPECT_EQ(r.axis.MoveTo(1.0, false, 0.1), AxisResult::kNotEnabled);
  r.drive.PowerOn();
  EXPECT_EQ(r.axis.Boot(), AxisResult::kOk);
}

TEST(Cia402, EveryStateTransition) {
  Rig r;
  ASSERT_EQ(r.axis.Boot(), AxisResult::kOk);
  EXPECT_EQ(r.drive.state(), State::kSwitchOnDisabled);  // 0, 1 at power-on
  EXPECT_EQ(r.Cw(0x06), State::kReadyToSwitchOn);       // 2
  EXPECT_EQ(r.Cw(0x07), State::kSwitchedOn);            // 3
  EXPECT_EQ(r.Cw(0x0F), State::kOperationEnabled);      // 4
  EXPECT_EQ(r.Cw(0x07), State::kSwitchedOn);            // 5
  EXPECT_EQ(r.Cw(0x06), State::kReadyToSwitchOn);       // 6
  EXPECT_EQ(r.Cw(0x00), State::kSwitchOnDisabled);      // 7
  r.Cw(0x06);
  r.Cw(0x0F);  // 3 + 4 at once
  EXPECT_EQ(r.drive.state(), State::kOperationEnabled);
  // Alike line by line on purpose: one CiA 402 transition (numbered) after another, as the standard's table.
  EXPECT_EQ(r.Cw(0x06), State::kReadyToSwitchOn);   // 8
  r.Cw(0x0F);
  EXPECT_EQ(r.Cw(0x00), State::kSwitchOnDisabled);  // 9
  r.Cw(0x06);
  r.Cw(0x07);
  EXPECT_EQ(r.Cw(0x02), State::kSwitchOnDisabled);  // 10
  r.Cw(0x06);
  r.Cw(0x0F);
  auto start_moving = [&] {
    ASSERT_TRUE(r.axis.sdo().WriteU32(0x607A, 0, 80000).ok());
    r.Cw(0x1F);  // new set-point
    r.Cw(0x0F);
    ASSERT_GT(std::abs(r.drive.velocity_deg_s()), 0.0);
  };
  start_moving();
  EXPECT_EQ(r.Cw(0x02), State::kQuickStopActive);  // 11 (option 2: ramp, then ...)
  r.loop->RunFor(0.1);
  EXPECT_EQ(r.drive.state(), State::kSwitchOnDisabled);  // ... switch on disabled
  // 12: quick stop active -> disable voltage (option 6 stays in quick stop active).
  ASSERT_TRUE(r.axis.sdo().WriteU16(0x605A, 0, 6).ok());
  r.Cw(0x06);
  r.Cw(0x0F);
  EXPECT_EQ(r.Cw(0x0B), State::kQuickStopActive);
  r.loop->RunFor(0.1);
  EXPECT_EQ(r.drive.state(), State::kQuickStopActive);
  EXPECT_EQ(r.Cw(0x0F), State::kOperationEnabled);  // 16
  r.Cw(0x0B);
  EXPECT_EQ(r.Cw(0x00), State::kSwitchOnDisabled);  // 12
  // 13, 14: fault reaction -> fault; 15: fault reset.
  r.Cw(0x06);
  r.Cw(0x0F);
  start_moving();
  r.drive.InjectFault(co::kEmcyOverCurrent);
  EXPECT_EQ(r.drive.state(), State::kFaultReactionActive);
  r.loop->RunFor(0.01);
  EXPECT_EQ(r.drive.state(), State::kFault);
  EXPECT_EQ(r.Cw(0x0F), State::kFault);  // nothing but a reset leaves FAULT
  EXPECT_EQ(r.Cw(0x80), State::kSwitchOnDisabled);
  EXPECT_EQ(r.drive.od().GetUnsigned(0x603F, 0), 0u);
  // The statusword reports each state by CiA 402's bit patterns.
  auto sw = r.axis.sdo().Read(0x6041, 0);
  ASSERT_TRUE(sw.ok());
  EXPECT_EQ(cia402::DecodeState(static_cast<uint16_t>(sw.AsU32())), State::kSwitchOnDisabled);
}

TEST(Cia402, SetPointHandshakeOnThePdos) {
  Rig r;
  ASSERT_EQ(r.axis.Enable(3.0), AxisResult::kOk);
  r.seen.clear();
  ASSERT_EQ(r.axis.MoveTo(10.0, false, 0.5), AxisResult::kOk);
  ASSERT_EQ(r.axis.WaitTargetReached(2.0), AxisResult::kOk);
  // RPDO1 (bit 4 set) -> TPDO1 (bit 12) -> RPDO1 (bit 4 clear) -> TPDO1 (bit 12 clear) -> ... bit 10.
  std::vector<std::string> steps;
  for (const auto& f : r.seen) {
    if (f.id == 0x211) steps.push_back((co::GetU16(f.data.data()) & 0x10) ? "rpdo:new" : "rpdo:clear");
    if (f.id == 0x191) {
      const uint16_t sw = co::GetU16(f.data.data());
      steps.push_back(std::string("tpdo:") + ((sw & 0x1000) ? "ack" : "noack") + ((sw & 0x400) ? "+reached" : ""));
    }
  }
  ASSERT_GE(steps.size(), 5u);
  EXPECT_EQ(steps[0], "rpdo:new");
  EXPECT_EQ(steps[1], "tpdo:ack");
  EXPECT_EQ(steps[2], "rpdo:clear");
  EXPECT_EQ(steps[3], "tpdo:noack");
  EXPECT_EQ(steps.back(), "tpdo:noack+reached");
  EXPECT_GT(r.axis.last_setpoint_ack_s(), r.axis.last_setpoint_sent_s());
  EXPECT_LT(r.axis.last_setpoint_ack_s() - r.axis.last_setpoint_sent_s(), 0.001);
}

TEST(Cia402, SyncDrivenTpdo2ReportsMotion) {
  Rig r;
  ASSERT_EQ(r.axis.Enable(3.0), AxisResult::kOk);
  ASSERT_EQ(r.axis.MoveTo(80.0, false, 0.5), AxisResult::kOk);
  r.loop->RunFor(0.3);
  EXPECT_GT(r.axis.velocity_deg_s(), 10.0);
  EXPECT_GT(r.axis.actual_position_deg(), 5.0);
  EXPECT_LT(r.axis.actual_position_deg(), 79.0);
  EXPECT_GT(r.master.counters().sync_sent, 10u);
}

TEST(Cia402, SoftwareLimitsClientAndDrive) {
  Rig r;
  ASSERT_EQ(r.axis.Enable(3.0), AxisResult::kOk);
  EXPECT_EQ(r.axis.MoveTo(91.0, false, 0.5), AxisResult::kLimit);
  EXPECT_EQ(r.axis.MoveTo(-100.0, true, 0.5), AxisResult::kLimit);
  EXPECT_EQ(r.drive.counters().setpoints, 0u);
  // A set-point past the limit sent straight to the drive is clamped (bit 11).
  CanFrame f = CanFrame::Make(0x211, {0x3F, 0x00, 0, 0, 0, 0});
  co::PutU32(f.data.data() + 2, 200000);
  r.sniffer->Send(f);
  r.loop->RunFor(2.0);
  EXPECT_NEAR(r.drive.position_deg(), 90.0, 1e-9);
  EXPECT_TRUE(r.drive.statusword() & cia402::kSwInternalLimit);
}

TEST(Cia402, DriveHonoursRelativeSetPoints) {
  Rig r;
  ASSERT_EQ(r.axis.Enable(3.0), AxisResult::kOk);
  ASSERT_EQ(r.axis.MoveTo(10.0, false, 0.5), AxisResult::kOk);
  ASSERT_EQ(r.axis.WaitTargetReached(2.0), AxisResult::kOk);
  // Controlword bit 6 (relative), straight on RPDO1: +5 deg twice.
  for (int i = 0; i < 2; ++i) {
    CanFrame f = CanFrame::Make(0x211, {0x7F, 0x00, 0, 0, 0, 0});
    co::PutU32(f.data.data() + 2, 5000);
    r.sniffer->Send(f);
    r.loop->RunFor(0.01);
    r.sniffer->Send(CanFrame::Make(0x211, {0x0F, 0x00, 0x88, 0x13, 0, 0}));
    r.loop->RunFor(1.0);
  }
  EXPECT_NEAR(r.drive.position_deg(), 20.0, 0.01);
}

TEST(Cia402, QuickStopAndHalt) {
  Rig r;
  ASSERT_EQ(r.axis.Enable(3.0), AxisResult::kOk);
  ASSERT_EQ(r.axis.MoveTo(80.0, false, 0.5), AxisResult::kOk);
  r.loop->RunFor(0.3);
  ASSERT_GT(std::abs(r.drive.velocity_deg_s()), 1.0);
  ASSERT_EQ(r.axis.Halt(true, 1.0), AxisResult::kOk);
  EXPECT_EQ(r.drive.velocity_deg_s(), 0.0);
  EXPECT_EQ(r.drive.state(), State::kOperationEnabled);
  const double held = r.drive.position_deg();
  EXPECT_LT(held, 79.0);
  ASSERT_EQ(r.axis.Halt(false, 1.0), AxisResult::kOk);
  ASSERT_EQ(r.axis.WaitTargetReached(3.0), AxisResult::kOk);
  EXPECT_NEAR(r.drive.position_deg(), 80.0, 0.01);
  ASSERT_EQ(r.axis.MoveTo(-80.0, false, 0.5), AxisResult::kOk);
  r.loop->RunFor(0.3);
  ASSERT_EQ(r.axis.QuickStop(1.0), AxisResult::kOk);
  EXPECT_EQ(r.drive.velocity_deg_s(), 0.0);
  EXPECT_EQ(r.drive.state(), State::kSwitchOnDisabled);  // 0x605A = 2
  EXPECT_EQ(r.axis.MoveTo(0.0, false, 0.5), AxisResult::kNotEnabled);
  ASSERT_EQ(r.axis.Enable(1.0), AxisResult::kOk);
  ASSERT_EQ(r.axis.MoveTo(0.0, false, 0.5), AxisResult::kOk);
  EXPECT_EQ(r.axis.WaitTargetReached(3.0), AxisResult::kOk);
}

TEST(Cia402, ControllerHeartbeatLossStopsTheDrive) {
  Rig r;
  ASSERT_EQ(r.axis.Enable(3.0), AxisResult::kOk);
  ASSERT_EQ(r.axis.MoveTo(-80.0, false, 0.5), AxisResult::kOk);
  r.loop->RunFor(0.3);
  ASSERT_GT(std::abs(r.drive.velocity_deg_s()), 10.0);
  r.master.StopHeartbeat();  // the controller dies
  r.loop->RunFor(0.5);       // > 0x1016's 300 ms + the quick stop ramp
  EXPECT_EQ(r.drive.velocity_deg_s(), 0.0);
  EXPECT_EQ(r.drive.state(), State::kSwitchOnDisabled);
  EXPECT_EQ(r.drive.nmt_state(), co::NmtState::kPreOperational);  // 0x1029:1 = 0
  EXPECT_EQ(r.drive.counters().controller_losses, 1u);
  EXPECT_GT(r.drive.position_deg(), -79.0);
  ASSERT_TRUE(r.axis.fault());
  EXPECT_EQ(r.axis.fault()->error_code, co::kEmcyHeartbeat);  // the drive's EMCY
}

TEST(Cia402, ControllerLossOptionsFaultAndStopped) {
  EmulatedAxis c = Pan();
  c.axis.abort_connection_option = 1;
  c.axis.comm_error_behaviour = 2;
  Rig r(c);
  ASSERT_EQ(r.axis.Enable(3.0), AxisResult::kOk);
  ASSERT_EQ(r.axis.MoveTo(80.0, false, 0.5), AxisResult::kOk);
  r.master.StopHeartbeat();
  r.loop->RunFor(0.6);
  EXPECT_EQ(r.drive.velocity_deg_s(), 0.0);
  EXPECT_EQ(r.drive.state(), State::kFault);
  EXPECT_EQ(r.drive.od().GetUnsigned(0x603F, 0), co::kEmcyHeartbeat);
  EXPECT_EQ(r.drive.nmt_state(), co::NmtState::kStopped);
}

TEST(Cia402, NmtStopWhileEnabledStopsTheMotor) {
  Rig r;
  ASSERT_EQ(r.axis.Enable(3.0), AxisResult::kOk);
  ASSERT_EQ(r.axis.MoveTo(80.0, false, 0.5), AxisResult::kOk);
  r.loop->RunFor(0.2);
  r.master.SendNmt(co::NmtCommand::kStop, 0x11);
  r.loop->RunFor(0.3);
  EXPECT_EQ(r.drive.nmt_state(), co::NmtState::kStopped);
  EXPECT_EQ(r.drive.velocity_deg_s(), 0.0);
  // Stopped: no SDO answers; pre-operational: SDO again, no PDOs.
  EXPECT_EQ(r.axis.sdo().Read(0x1000, 0).abort_code, co::kAbortTimeout);
  r.master.SendNmt(co::NmtCommand::kEnterPreOperational, 0);
  r.loop->RunFor(0.01);
  EXPECT_TRUE(r.axis.sdo().Read(0x1000, 0).ok());
  // Reset communication: boot-up again, pre-operational.
  r.master.SendNmt(co::NmtCommand::kResetCommunication, 0x11);
  r.loop->RunFor(0.1);
  EXPECT_EQ(r.drive.nmt_state(), co::NmtState::kPreOperational);
  EXPECT_EQ(r.drive.od().GetUnsigned(0x1017, 0), 0u);  // communication defaults back
}

TEST(Cia402, DriveHeartbeatLossIsABusError) {
  Rig r;
  ASSERT_EQ(r.axis.Enable(3.0), AxisResult::kOk);
  r.drive.PowerOff();
  r.loop->RunFor(0.5);
  ASSERT_TRUE(r.axis.fault());
  EXPECT_NE(r.axis.fault()->message.find("heartbeat lost"), std::string::npos);
  EXPECT_EQ(r.axis.MoveTo(1.0, false, 0.5), AxisResult::kBusError);
}

TEST(Cia402, EmcyFaultAndRecovery) {
  Rig r;
  ASSERT_EQ(r.axis.Enable(3.0), AxisResult::kOk);
  ASSERT_EQ(r.axis.MoveTo(50.0, false, 0.5), AxisResult::kOk);
  r.loop->RunFor(0.1);
  r.drive.InjectFault(co::kEmcyOverCurrent);
  EXPECT_EQ(r.axis.WaitTargetReached(2.0), AxisResult::kFault);
  ASSERT_TRUE(r.axis.fault());
  EXPECT_EQ(r.axis.fault()->error_code, co::kEmcyOverCurrent);
  EXPECT_NE(r.axis.fault()->message.find("EMCY 0x2310"), std::string::npos);
  EXPECT_EQ(r.axis.MoveTo(0.0, false, 0.5), AxisResult::kFault);
  r.loop->RunFor(0.1);
  EXPECT_EQ(r.drive.velocity_deg_s(), 0.0);
  ASSERT_EQ(r.axis.Enable(2.0), AxisResult::kOk);  // fault reset, then enable
  EXPECT_FALSE(r.axis.fault());
  EXPECT_EQ(r.axis.MoveTo(0.0, false, 0.5), AxisResult::kOk);
  EXPECT_EQ(r.axis.WaitTargetReached(3.0), AxisResult::kOk);
  EXPECT_EQ(r.axis.counters().emcy, 2u);  // the fault and the error reset
}

// The fault reaction stops the motor and the drive reports FAULT with bit 10
// (standstill) set: that is not the move's target reached.
TEST(Cia402, AMoveStoppedByAFaultIsNotReportedReached) {
  Rig r;
  ASSERT_EQ(r.axis.Enable(3.0), AxisResult::kOk);
  int reached = 0;
  r.axis.OnTargetReached([&] { ++reached; });
  ASSERT_EQ(r.axis.MoveTo(50.0, false, 0.5), AxisResult::kOk);
  r.loop->RunFor(0.1);
  r.drive.InjectFault(co::kEmcyOverCurrent);
  r.loop->RunFor(1.0);
  EXPECT_EQ(r.drive.state(), State::kFault);
  EXPECT_NE(r.axis.statusword() & cia402::kSwTargetReached, 0);
  EXPECT_EQ(reached, 0);
  EXPECT_FALSE(r.axis.target_reached());
  EXPECT_EQ(r.axis.WaitTargetReached(0.1), AxisResult::kFault);
}

TEST(Cia402, HomeHereStart) {
  EmulatedAxis c = Pan();
  c.axis.start = "home-here";
  c.axis.home_deg = 12.5;
  c.drive.power_on_deg = -3.0;
  Rig r(c);
  ASSERT_EQ(r.axis.Enable(3.0), AxisResult::kOk);
  EXPECT_NEAR(r.axis.actual_position_deg(), 12.5, 1e-9);
  EXPECT_NEAR(r.drive.position_deg(), 12.5, 1e-9);
  EXPECT_EQ(r.drive.od().GetSigned(0x6060, 0), 1);
  ASSERT_EQ(r.axis.MoveTo(20.0, false, 0.5), AxisResult::kOk);
  EXPECT_EQ(r.axis.WaitTargetReached(2.0), AxisResult::kOk);
}

TEST(Cia402, MalformedTrafficIsCountedNeverFatal) {
  Rig r;
  ASSERT_EQ(r.axis.Enable(3.0), AxisResult::kOk);
  auto& s = *r.sniffer;
  s.Send(CanFrame::Make(0x000, {0x01}));                  // NMT, wrong length
  s.Send(CanFrame::Make(0x000, {0x55, 0x11}));            // unknown NMT command
  s.Send(CanFrame::Make(0x211, {0x0F}));                  // RPDO too short
  s.Send(CanFrame::Make(0x191, {0x37}));                  // TPDO1 too short
  s.Send(CanFrame::Make(0x711, {0x05, 0x00, 0x00}));      // heartbeat, wrong length
  s.Send(CanFrame::Make(0x711, {0x33}));                  // heartbeat, unknown state
  s.Send(CanFrame::Make(0x091, {0x10}));                  // EMCY, wrong length
  s.Send(CanFrame::Make(0x123, {1, 2, 3}));               // unknown COB-ID
  s.Send(CanFrame::Make(0x591, {0x60, 0, 0, 0, 0, 0, 0, 0}));  // SDO response nobody asked for
  r.loop->RunFor(0.05);
  EXPECT_EQ(r.drive.counters().malformed, 3u);
  EXPECT_EQ(r.master.counters().malformed, 3u);
  EXPECT_EQ(r.axis.counters().malformed_pdo, 1u);
  EXPECT_GE(r.master.counters().unknown_cob_id, 1u);
  // Random garbage: every COB-ID, length and payload.
  std::mt19937 rng(11);
  for (int i = 0; i < 20000; ++i) {
    CanFrame f;
    f.id = rng() & 0x7FF;
    if (f.id == 0x000 || f.id == 0x211 || (f.id & 0x7F) == 0x11) continue;  // keep the drive's own services
    f.dlc = rng() % 9;
    for (auto& b : f.data) b = static_cast<uint8_t>(rng());
    f.rtr = (rng() % 16) == 0;
    if (f.rtr) f.dlc = 0;
    s.Send(f);
    r.loop->RunFor(0.0005);  // ~25 % bus load: the drive and the master keep their heartbeats
  }
  r.loop->RunFor(0.1);
  EXPECT_FALSE(r.axis.fault()) << r.axis.fault()->message;
  ASSERT_EQ(r.axis.MoveTo(5.0, false, 0.5), AxisResult::kOk);
  EXPECT_EQ(r.axis.WaitTargetReached(2.0), AxisResult::kOk);
}

TEST(Cia402, ThreeAxesShareOneBus) {
  auto loop = EventLoop::MakeVirtual();
  MemoryBusHub hub(*loop);
  auto master_bus = hub.Connect();
  CanOpenMaster master(*loop, *master_bus);
  std::vector<std::unique_ptr<CanBus>> buses;
  std::vector<std::unique_ptr<DriveEmulator>> drives;
  std::vector<std::unique_ptr<Cia402Axis>> axes;
  for (const auto& c : LoadEmulatedAxes(std::string(VERGE_SOURCE_DIR) + "/deploy/axes")) {
    buses.push_back(hub.Connect());
    drives.push_back(std::make_unique<DriveEmulator>(*loop, *buses.back(), c, c.axis.node_id));
    axes.push_back(std::make_unique<Cia402Axis>(master, c.axis));
  }
  for (auto& a : axes) ASSERT_EQ(a->Enable(3.0), AxisResult::kOk) << a->name();
  for (auto& a : axes) ASSERT_EQ(a->MoveTo(10.0, false, 0.5), AxisResult::kOk);
  for (auto& a : axes) ASSERT_EQ(a->WaitTargetReached(2.0), AxisResult::kOk);
  for (auto& d : drives) EXPECT_NEAR(d->position_deg(), 10.0, 0.01);
  EXPECT_NEAR(axes[2]->actual_position_deg(), 10.0, 0.001);  // vergence: 2000 counts/deg
}

}  // namespace
}  // namespace verge::can

namespace verge::can {
namespace {

// The `drive:` section is the emulator's: bad keys or values in it are
// InputErrors naming the file and the key when the emulator loads the axis,
// while the real client (LoadAxisConfig) reads the same file without it.
TEST(EmulatedAxisFile, BadDriveSectionIsNamedAndTheClientIgnoresIt) {
  const std::string dir = ::testing::TempDir();
  const std::string pan = std::string(VERGE_SOURCE_DIR) + "/deploy/axes/pan.yaml";
  std::ifstream in(pan);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string base = text.substr(0, text.find("\ndrive:") + 1);
  ASSERT_NE(base.size(), text.size() + 1) << "pan.yaml has no drive: section";
  auto write = [&](const std::string& name, const std::string& drive) {
    const std::string path = dir + "/" + name;
    std::ofstream(path) << base << drive;
    return path;
  };
  const std::string typo = write("typo.yaml", "drive:\n  max_velocty_deg_s: 90\n");
  const std::string range = write("range.yaml", "drive:\n  max_velocity_deg_s: -1\n");
  for (const auto& [path, key] : {std::pair{typo, std::string("max_velocty_deg_s")},
                                  std::pair{range, std::string("max_velocity_deg_s")}}) {
    try {
      LoadEmulatedAxis(path);
      ADD_FAILURE() << path << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
    EXPECT_EQ(LoadAxisConfig(path).name, "pan");  // the client does not read drive:
  }
  EXPECT_NEAR(LoadEmulatedAxis(pan).drive.limits.max_velocity, 120.0, 1e-9);
}

}  // namespace
}  // namespace verge::can
