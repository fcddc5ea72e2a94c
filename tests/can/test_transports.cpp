// Transports: SocketCAN frame conversion and error-frame decoding (real
// struct can_frame as the kernel delivers it), CAN over UDP (cannelloni
// layout) between two sockets on 127.0.0.1, the bus spec parser, and the
// fault-injecting wrapper end to end (error-passive, bus-off, restart).
#include <gtest/gtest.h>
#include <linux/can.h>
#include <linux/can/error.h>
#include <sys/socket.h>

#include "can/bus_factory.h"
#include "can/canopen_master.h"
#include "can/cia402_axis.h"
#include "emulator/drive_emulator.h"
#include "can/fault_bus.h"
#include "can/memory_bus.h"
#include "can/socketcan_bus.h"
#include "can/udp_bus.h"
#include "common/error.h"
#include "support/ports.h"

namespace verge::can {
namespace {

using verge::testing::FreeConsecutiveUdpPorts;
using verge::testing::FreeUdpPorts;

// One axis of deploy/axes/ (`name`) end to end: a master on `master_bus` and
// the emulated drive on `drive_bus`.
struct AxisOnBuses {
  EmulatedAxis emulated;
  CanOpenMaster master;
  DriveEmulator drive;
  Cia402Axis axis;
  AxisOnBuses(EventLoop& loop, CanBus& master_bus, CanBus& drive_bus, const std::string& name, MasterConfig mc = {})
      : emulated(LoadEmulatedAxis(std::string(VERGE_SOURCE_DIR) + "/deploy/axes/" + name + ".yaml")),
        master(loop, master_bus, mc),
        drive(loop, drive_bus, emulated),
        axis(master, emulated.axis) {}
};

// "udp:127.0.0.1:<local>[:<remote>][,monitor=<port>]" (0: left out).
std::string UdpSpec(uint16_t local, uint16_t remote = 0, uint16_t monitor = 0) {
  std::string spec = "udp:127.0.0.1:" + std::to_string(local);
  if (remote) spec += ":" + std::to_string(remote);
  if (monitor) spec += ",monitor=" + std::to_string(monitor);
  return spec;
}

TEST(SocketCan, KernelFrameConversion) {
  can_frame cf{};
  cf.can_id = 0x1234567 | CAN_EFF_FLAG;
  cf.len = 3;
  cf.data[0] = 0xAA;
  CanFrame f = SocketCanBus::FromKernel(cf);
  EXPECT_TRUE(f.extended);
  EXPECT_EQ(f.id, 0x1234567u);
  EXPECT_EQ(f.dlc, 3);
  can_frame back;
  SocketCanBus::ToKernel(f, &back);
  EXPECT_EQ(back.can_id, cf.can_id);
  cf = {};
  cf.can_id = 0x701 | CAN_RTR_FLAG;
  f = SocketCanBus::FromKernel(cf);
  EXPECT_TRUE(f.rtr);
  EXPECT_EQ(f.id, 0x701u);
}

// Error frames exactly as drivers/net/can/dev and sja1000 build them.
TEST(SocketCan, ErrorFramesDriveTheBusState) {
  auto loop = EventLoop::MakeVirtual();
  MemoryBusHub hub(*loop);
  auto inner = hub.Connect();
  CanBus& bus = *inner;
  std::vector<BusState> states;
  std::vector<std::string> errors;
  bus.OnStateChange([&](BusState s) { states.push_back(s); });
  bus.OnError([&](const ErrorFrameInfo& i, const CanFrame&) { errors.push_back(i.description); });
  auto deliver = [&](uint32_t can_id, std::array<uint8_t, 8> data) {
    can_frame cf{};
    cf.can_id = can_id | CAN_ERR_FLAG;
    cf.len = CAN_ERR_DLC;
    std::copy(data.begin(), data.end(), cf.data);
    bus.DeliverReceived(SocketCanBus::FromKernel(cf));
  };
  deliver(CAN_ERR_CRTL | CAN_ERR_CNT, {0, CAN_ERR_CRTL_TX_WARNING, 0, 0, 0, 0, 97, 0});
  deliver(CAN_ERR_CRTL | CAN_ERR_CNT, {0, CAN_ERR_CRTL_TX_PASSIVE, 0, 0, 0, 0, 128, 0});
  deliver(CAN_ERR_PROT | CAN_ERR_BUSERROR, {0, 0, CAN_ERR_PROT_BIT1, CAN_ERR_PROT_LOC_ACK, 0, 0, 0, 0});
  deliver(CAN_ERR_BUSOFF, {});
  EXPECT_FALSE(bus.Send(CanFrame::Make(0x100, {1})));  // off the bus: refused
  deliver(CAN_ERR_RESTARTED, {});
  EXPECT_TRUE(bus.Send(CanFrame::Make(0x100, {1})));
  ASSERT_EQ(states.size(), 4u);
  EXPECT_EQ(states[0], BusState::kErrorWarning);
  EXPECT_EQ(states[1], BusState::kErrorPassive);
  EXPECT_EQ(states[2], BusState::kBusOff);
  EXPECT_EQ(states[3], BusState::kErrorActive);
  EXPECT_EQ(bus.stats().error_frames, 5u);
  EXPECT_EQ(bus.stats().bus_off_events, 1u);
  EXPECT_NE(errors[2].find("recessive bit error"), std::string::npos) << errors[2];
}

TEST(SocketCan, LiveSocketOrSkip) {
  const int fd = ::socket(PF_CAN, SOCK_RAW, CAN_RAW);
  if (fd < 0) {
    // This kernel has no CAN (errno 97 on these machines); tests/kernel runs it under qemu.
    auto loop = EventLoop::MakeVirtual();
    EXPECT_THROW(SocketCanBus(*loop, "vcan0"), std::runtime_error);
    GTEST_SKIP() << "socket(PF_CAN) failed: " << std::strerror(errno) << "; see tests/kernel";
  }
  ::close(fd);
  auto loop = EventLoop::MakeVirtual();
  EXPECT_THROW(SocketCanBus(*loop, "nosuchcan9"), InputError);
}

TEST(Udp, CannelloniLayout) {
  CanFrame a = CanFrame::Make(0x601, {0x40, 0x00, 0x10, 0x00, 0, 0, 0, 0});
  CanFrame b;
  b.id = 0x1ABCDE;
  b.extended = true;
  b.dlc = 1;
  b.data[0] = 7;
  CanFrame r;
  r.id = 0x711;
  r.rtr = true;
  r.dlc = 1;
  const auto pkt = UdpCanBus::Encode({a, b, r}, 9);
  // header: version 2, DATA, seq 9, count 3 (big-endian)
  ASSERT_GE(pkt.size(), 5u);
  EXPECT_EQ(pkt[0], 2);
  EXPECT_EQ(pkt[1], 0);
  EXPECT_EQ(pkt[2], 9);
  EXPECT_EQ(pkt[3], 0);
  EXPECT_EQ(pkt[4], 3);
  // first frame: can_id big-endian, len, data
  EXPECT_EQ(pkt[5], 0x00);
  EXPECT_EQ(pkt[7], 0x06);
  EXPECT_EQ(pkt[8], 0x01);
  EXPECT_EQ(pkt[9], 8);
  EXPECT_EQ(pkt.size(), 5u + (5 + 8) + (5 + 1) + 5);  // no data for the remote request
  EXPECT_EQ(pkt[18], 0x80);                           // CAN_EFF_FLAG in the top byte
  std::string problem;
  auto frames = UdpCanBus::Decode(pkt.data(), pkt.size(), &problem);
  ASSERT_TRUE(frames) << problem;
  ASSERT_EQ(frames->size(), 3u);
  EXPECT_EQ((*frames)[1].id, 0x1ABCDEu);
  EXPECT_TRUE((*frames)[1].extended);
  EXPECT_TRUE((*frames)[2].rtr);
  // Malformed packets say what is wrong.
  std::vector<uint8_t> bad = pkt;
  bad[0] = 1;
  EXPECT_FALSE(UdpCanBus::Decode(bad.data(), bad.size(), &problem));
  EXPECT_NE(problem.find("version"), std::string::npos);
  EXPECT_FALSE(UdpCanBus::Decode(pkt.data(), pkt.size() - 2, &problem));
  bad = pkt;
  bad[9] = 12;
  EXPECT_FALSE(UdpCanBus::Decode(bad.data(), bad.size(), &problem));
  EXPECT_FALSE(UdpCanBus::Decode(pkt.data(), 3, &problem));
}

TEST(Udp, TwoProcessesWorthOfSocketsRunTheAxis) {
  auto loop = EventLoop::MakeReal();
  const uint16_t p = FreeConsecutiveUdpPorts(2);
  auto client_side = MakeBus(*loop, UdpSpec(p));  // the remote port is the next one
  auto drive_side = MakeBus(*loop, UdpSpec(static_cast<uint16_t>(p + 1), p));
  AxisOnBuses rig(*loop, *client_side, *drive_side, "vergence");
  Cia402Axis& axis = rig.axis;
  ASSERT_EQ(axis.Enable(3.0), AxisResult::kOk) << (axis.fault() ? axis.fault()->message : "");
  ASSERT_EQ(axis.MoveTo(12.0, false, 0.5), AxisResult::kOk);
  ASSERT_EQ(axis.WaitTargetReached(3.0), AxisResult::kOk);
  EXPECT_NEAR(axis.actual_position_deg(), 12.0, 0.01);
  auto name = axis.sdo().Read(0x1008, 0);  // segmented over UDP
  ASSERT_TRUE(name.ok()) << name.error;
  EXPECT_EQ(name.AsString(), "verge CiA 402 drive emulator");
  EXPECT_EQ(client_side->stats().rx_malformed, 0u);
}

// Both ends mirror what they send to a monitor port; a listen-only bus there
// sees the whole conversation once (what candump sees on SocketCAN).
TEST(Udp, MonitorPortSeesBothDirectionsOnce) {
  auto loop = EventLoop::MakeReal();
  const std::vector<uint16_t> p = FreeUdpPorts(3);  // client, drive, monitor
  auto monitor = MakeBus(*loop, "udp-monitor:127.0.0.1:" + std::to_string(p[2]));
  auto client_side = MakeBus(*loop, UdpSpec(p[0], p[1], p[2]));
  auto drive_side = MakeBus(*loop, UdpSpec(p[1], p[0], p[2]));
  std::vector<CanFrame> seen;
  monitor->OnFrame([&](const CanFrame& f) { seen.push_back(f); });
  AxisOnBuses rig(*loop, *client_side, *drive_side, "vergence");
  Cia402Axis& axis = rig.axis;
  ASSERT_EQ(axis.Enable(3.0), AxisResult::kOk) << (axis.fault() ? axis.fault()->message : "");
  ASSERT_EQ(axis.MoveTo(5.0, false, 0.5), AxisResult::kOk);
  ASSERT_EQ(axis.WaitTargetReached(3.0), AxisResult::kOk);
  // Heartbeats and SYNC keep going: bound the copies from both sides.
  auto sent = [&] { return client_side->stats().tx_frames + drive_side->stats().tx_frames; };
  loop->RunFor(0.05);
  const uint64_t sent_then = sent();
  EXPECT_LE(seen.size(), sent_then);  // never more copies than frames (no duplicates)
  loop->RunFor(0.1);
  EXPECT_GE(seen.size(), sent_then);  // and none lost
  EXPECT_LE(seen.size(), sent());
  std::map<std::string, int> kinds;
  for (const auto& f : seen) ++kinds[CanOpenFunction(f)];
  EXPECT_GT(kinds["sdo"], 0);
  EXPECT_GT(kinds["rpdo"], 0);
  EXPECT_GT(kinds["tpdo"], 0);
  EXPECT_GT(kinds["heartbeat"], 0);
  EXPECT_GT(kinds["nmt"], 0);
  // Listen-only: it sends nothing.
  EXPECT_FALSE(monitor->Send(CanFrame::Make(0x123, {1})));
  EXPECT_EQ(monitor->stats().rx_malformed, 0u);
}

TEST(Udp, MirroringWithoutAListenerLeavesTheLinkAlone) {
  auto loop = EventLoop::MakeReal();
  const std::vector<uint16_t> p = FreeUdpPorts(3);
  auto a = MakeBus(*loop, UdpSpec(p[0], p[1], p[2]));  // nobody on p[2]
  auto b = MakeBus(*loop, UdpSpec(p[1], p[0]));
  int got = 0;
  b->OnFrame([&](const CanFrame&) { ++got; });
  for (int i = 0; i < 50; ++i) {
    ASSERT_TRUE(a->Send(CanFrame::Make(0x181, {static_cast<uint8_t>(i)})));
    loop->RunFor(0.002);
  }
  loop->RunFor(0.05);
  EXPECT_EQ(got, 50);
  EXPECT_EQ(a->stats().tx_frames, 50u);
}

TEST(BusFactory, SpecsAreCheckedWithClearErrors) {
  auto loop = EventLoop::MakeVirtual();
  auto expect_error = [&](const std::string& spec, const std::string& fragment) {
    try {
      MakeBus(*loop, spec);
      ADD_FAILURE() << "accepted " << spec;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(spec), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  expect_error("pcan:usb0", "unknown CAN transport");
  expect_error("udp:127.0.0.1", "expected udp:");
  expect_error("udp:127.0.0.1:70000", "port");
  expect_error("udp:10.0.0.1:20000", "stays on this host");
  expect_error("socketcan:", "expected socketcan:");
  expect_error("udp:127.0.0.1:20000:20001,mirror=3", "unknown option");
  expect_error("udp:127.0.0.1:20000:20001,monitor=x", "port");
  expect_error("udp:127.0.0.1:20000:20001,monitor=20001", "monitor port must differ");
  expect_error("udp-monitor:127.0.0.1", "expected udp-monitor:");
  expect_error("udp-monitor:10.0.0.1:20000", "stays on this host");
}

TEST(FaultBus, ErrorPassiveBusOffAndRestartEndToEnd) {
  auto loop = EventLoop::MakeVirtual();
  MemoryBusHub hub(*loop);
  FaultInjectingBus fbus(*loop, hub.Connect());
  auto drive_bus = hub.Connect();
  MasterConfig mc;
  mc.restart_delay_s = 0.05;
  AxisOnBuses rig(*loop, fbus, *drive_bus, "pan", mc);
  Cia402Axis& axis = rig.axis;
  std::vector<BusState> states;
  rig.master.OnBusState([&](BusState s) { states.push_back(s); });
  ASSERT_EQ(axis.Enable(3.0), AxisResult::kOk);

  // Error-passive: a warning state, the axis keeps working.
  fbus.InjectState(BusState::kErrorPassive, 130, 0);
  EXPECT_EQ(fbus.state(), BusState::kErrorPassive);
  ASSERT_EQ(axis.MoveTo(10.0, false, 0.5), AxisResult::kOk);
  ASSERT_EQ(axis.WaitTargetReached(2.0), AxisResult::kOk);
  fbus.InjectState(BusState::kErrorActive);

  // Bus-off: reported, moves refused as bus errors, the master restarts the controller.
  fbus.set_restart_delay_s(0.02);
  fbus.InjectState(BusState::kBusOff);
  EXPECT_EQ(axis.MoveTo(20.0, false, 0.5), AxisResult::kBusError);
  ASSERT_TRUE(axis.fault());
  EXPECT_NE(axis.fault()->message.find("is off"), std::string::npos);
  loop->RunFor(0.1);  // restart_delay 0.05 + controller 0.02 < heartbeat timeouts
  EXPECT_EQ(fbus.state(), BusState::kErrorActive);
  EXPECT_FALSE(axis.fault());
  ASSERT_EQ(axis.MoveTo(20.0, false, 0.5), AxisResult::kOk);
  ASSERT_EQ(axis.WaitTargetReached(2.0), AxisResult::kOk);
  EXPECT_NEAR(rig.drive.position_deg(), 20.0, 0.01);
  const std::vector<BusState> want = {BusState::kErrorPassive, BusState::kErrorActive, BusState::kBusOff,
                                      BusState::kErrorActive};
  EXPECT_EQ(states, want);
  EXPECT_EQ(fbus.stats().bus_off_events, 1u);
  EXPECT_EQ(fbus.stats().restarts, 1u);
}

// Alike ErrorPassiveBusOffAndRestartEndToEnd on purpose: each case's bus and master options in sight.
TEST(FaultBus, LongBusOffStopsTheDriveByHeartbeat) {
  auto loop = EventLoop::MakeVirtual();
  MemoryBusHub hub(*loop);
  FaultInjectingBus fbus(*loop, hub.Connect());
  auto drive_bus = hub.Connect();
  MasterConfig mc;
  mc.restart_delay_s = 0;  // nobody restarts: the controller stays off the bus
  AxisOnBuses rig(*loop, fbus, *drive_bus, "pan", mc);
  Cia402Axis& axis = rig.axis;
  ASSERT_EQ(axis.Enable(3.0), AxisResult::kOk);
  ASSERT_EQ(axis.MoveTo(-80.0, false, 0.5), AxisResult::kOk);
  loop->RunFor(0.2);
  fbus.InjectState(BusState::kBusOff);
  loop->RunFor(1.0);
  EXPECT_EQ(rig.drive.velocity_deg_s(), 0.0);
  EXPECT_EQ(rig.drive.state(), cia402::State::kSwitchOnDisabled);
  EXPECT_EQ(axis.WaitTargetReached(0.1), AxisResult::kBusError);
}

TEST(FaultBus, LossyBusStillBootsWithinTimeouts) {
  auto loop = EventLoop::MakeVirtual();
  MemoryBusHub hub(*loop);
  FaultInjectingBus fbus(*loop, hub.Connect(), 5);
  auto drive_bus = hub.Connect();
  AxisOnBuses rig(*loop, fbus, *drive_bus, "pan");
  Cia402Axis& axis = rig.axis;
  fbus.set_rx_drop_probability(1.0);  // deaf: the boot fails by timeout, naming the node
  EXPECT_EQ(axis.Boot(), AxisResult::kTimeout);
  EXPECT_NE(axis.fault()->message.find("node 17"), std::string::npos);
  fbus.set_rx_drop_probability(0.0);
  EXPECT_EQ(axis.Boot(), AxisResult::kOk);
}

}  // namespace
}  // namespace verge::can
