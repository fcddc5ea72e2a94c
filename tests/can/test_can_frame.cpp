// Frames, candump text, error-frame decoding and the in-memory bus.
#include <gtest/gtest.h>
#include <linux/can.h>
#include <linux/can/error.h>

#include "can/can_error.h"
#include "can/can_frame.h"
#include "can/memory_bus.h"

namespace verge::can {

TEST(CanFrame, CandumpRoundTrip) {
  for (const char* text : {"123#DEADBEEF", "7FF#", "12345678#0011223344556677", "080#R", "701#R1"}) {
    std::string problem;
    auto f = ParseCandumpCompact(text, &problem);
    ASSERT_TRUE(f) << text << ": " << problem;
    EXPECT_EQ(ToCandumpCompact(*f), text);
  }
  auto f = ParseCandumpCompact("581#43.00.10", nullptr);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->dlc, 3);
  EXPECT_EQ(ToCandumpLog(*f, "vcan0", 1.5), "(1.500000) vcan0 581#430010");
}

TEST(CanFrame, CandumpRejectsGarbage) {
  for (const char* text : {"", "123", "8FF#00", "12#00", "123#0", "123#GG", "123#001122334455667788", "123#R9"}) {
    std::string problem;
    EXPECT_FALSE(ParseCandumpCompact(text, &problem)) << text;
    EXPECT_NE(problem.find("'"), std::string::npos);
  }
}

TEST(CanFrame, CandumpLogLines) {
  auto f = ParseCandumpCompact("581#4341100092010200", nullptr);
  ASSERT_TRUE(f);
  const std::string line = ToCandumpLog(*f, "can0", 1699999999.123456);
  std::string problem;
  auto l = ParseCandumpLog(line, &problem);
  ASSERT_TRUE(l) << problem;
  EXPECT_NEAR(l->unix_time_s, 1699999999.123456, 1e-6);
  EXPECT_EQ(l->interface, "can0");
  EXPECT_EQ(ToCandumpCompact(l->frame), "581#4341100092010200");
  // Newer can-utils append a direction flag; a CR LF ending is tolerated.
  l = ParseCandumpLog("(1700000000.000001) vcan0 080# T\r\n", &problem);
  ASSERT_TRUE(l) << problem;
  EXPECT_EQ(l->frame.id, 0x80u);
  EXPECT_EQ(l->frame.dlc, 0);
  for (const char* bad : {"", "1700000000.0 can0 123#00", "(1700000000) can0 123#00", "(17x.5) can0 123#00",
                          "(1.5)can0 123#00", "(1.5) can0", "(1.5) can0 123#0", "(1.5)  123#00",
                          "(1234567890123.5) can0 123#00", "(1.1234567890) can0 123#00"}) {
    EXPECT_FALSE(ParseCandumpLog(bad, &problem)) << bad;
    EXPECT_FALSE(problem.empty());
  }
}

TEST(CanFrame, CanOpenFunctions) {
  auto fn = [](const char* t) { return CanOpenFunction(*ParseCandumpCompact(t, nullptr)); };
  EXPECT_EQ(fn("000#0100"), "nmt");
  EXPECT_EQ(fn("080#"), "sync");
  EXPECT_EQ(fn("091#0000000000000000"), "emcy");
  EXPECT_EQ(fn("191#00"), "tpdo");
  EXPECT_EQ(fn("211#00"), "rpdo");
  EXPECT_EQ(fn("491#00"), "tpdo");
  EXPECT_EQ(fn("591#00"), "sdo");
  EXPECT_EQ(fn("611#00"), "sdo");
  EXPECT_EQ(fn("711#05"), "heartbeat");
  EXPECT_EQ(fn("12345678#00"), "other");
}

TEST(CanError, DecodesRealFormatFrames) {
  // As the sja1000 driver sends them (drivers/net/can/sja1000/sja1000.c).
  CanFrame passive;
  passive.error = true;
  passive.dlc = 8;
  passive.id = CAN_ERR_CRTL | CAN_ERR_CNT;
  passive.data[1] = CAN_ERR_CRTL_TX_PASSIVE;
  passive.data[6] = 130;
  passive.data[7] = 4;
  auto info = DecodeErrorFrame(passive);
  ASSERT_TRUE(info.state);
  EXPECT_EQ(*info.state, BusState::kErrorPassive);
  EXPECT_EQ(*info.tx_error_count, 130);
  EXPECT_NE(info.description.find("tx error-passive"), std::string::npos);

  CanFrame off;
  off.error = true;
  off.dlc = 8;
  off.id = CAN_ERR_BUSOFF;
  EXPECT_EQ(*DecodeErrorFrame(off).state, BusState::kBusOff);

  CanFrame prot;
  prot.error = true;
  prot.dlc = 8;
  prot.id = CAN_ERR_PROT | CAN_ERR_BUSERROR;
  prot.data[2] = CAN_ERR_PROT_STUFF;
  prot.data[3] = CAN_ERR_PROT_LOC_ACK;
  info = DecodeErrorFrame(prot);
  EXPECT_FALSE(info.state);
  EXPECT_NE(info.description.find("stuff error"), std::string::npos);

  auto restarted = DecodeErrorFrame(MakeRestartedErrorFrame());
  EXPECT_TRUE(restarted.restarted);
  EXPECT_EQ(*restarted.state, BusState::kErrorActive);

  auto warn = DecodeErrorFrame(MakeStateErrorFrame(BusState::kErrorWarning, 100, 0));
  EXPECT_EQ(*warn.state, BusState::kErrorWarning);
}

TEST(MemoryBus, DeliversToOthersAfterFrameTime) {
  auto loop = EventLoop::MakeVirtual();
  MemoryBusHub hub(*loop, 1000000);
  auto a = hub.Connect(), b = hub.Connect(), c = hub.Connect();
  int got_a = 0, got_b = 0, got_c = 0;
  double t_b = 0;
  a->OnFrame([&](const CanFrame&) { ++got_a; });
  b->OnFrame([&](const CanFrame& f) {
    ++got_b;
    t_b = f.timestamp_s;
  });
  c->SetFilters({{0x100, 0x7F0, false}});
  c->OnFrame([&](const CanFrame&) { ++got_c; });
  ASSERT_TRUE(a->Send(CanFrame::Make(0x123, {1, 2, 3, 4, 5, 6, 7, 8})));
  loop->RunFor(0.01);
  EXPECT_EQ(got_a, 0);
  EXPECT_EQ(got_b, 1);
  EXPECT_EQ(got_c, 0);
  EXPECT_EQ(c->stats().rx_filtered, 1u);
  EXPECT_NEAR(t_b, 135e-6, 20e-6);  // ~135 bits at 1 Mbit/s
  CanFrame bad;
  bad.id = 0x800;
  EXPECT_FALSE(a->Send(bad));
  EXPECT_EQ(a->stats().tx_refused, 1u);
}

}  // namespace verge::can
