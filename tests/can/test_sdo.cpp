// SDO client and server on the in-memory bus: expedited and segmented both
// ways, aborts, timeouts, toggle errors and malformed frames.
#include <gtest/gtest.h>

#include "can/canopen.h"
#include "can/memory_bus.h"
#include "can/sdo.h"

namespace verge::can {
namespace {

struct SdoFixture : ::testing::Test {
  std::unique_ptr<EventLoop> loop = EventLoop::MakeVirtual();
  MemoryBusHub hub{*loop};
  std::unique_ptr<CanBus> client_bus = hub.Connect();
  std::unique_ptr<CanBus> server_bus = hub.Connect();
  std::unique_ptr<CanBus> raw = hub.Connect();  // a third party that injects frames
  ObjectDictionary od;
  SdoServer server{*loop, [this](const CanFrame& f) { return server_bus->Send(f); }, 5, od};
  SdoClient client{*loop, [this](const CanFrame& f) { return client_bus->Send(f); }, 5, 0.2};

  SdoFixture() {
    od.Add(0x1000, 0, "device type", Access::kRO, 4, 0x00020192);
    od.Add(0x6081, 0, "profile velocity", Access::kRW, 4, 1000);
    od.AddString(0x1008, 0, "device name", Access::kConst, "verge CiA 402 drive emulator");
    od.AddString(0x2000, 0, "axis name", Access::kRW, "pan");
    od.Add(0x6060, 0, "mode", Access::kRW, 1, 0).on_write = [](std::span<const uint8_t> d) {
      return (d[0] == 1 || d[0] == 6) ? 0u : static_cast<uint32_t>(co::kAbortValueRange);
    };
    server_bus->OnFrame([this](const CanFrame& f) { server.HandleFrame(f); });
    client_bus->OnFrame([this](const CanFrame& f) { client.HandleFrame(f); });
  }
};

TEST_F(SdoFixture, ExpeditedUploadAndDownload) {
  auto r = client.Read(0x1000, 0);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.AsU32(), 0x00020192u);
  ASSERT_TRUE(client.WriteU32(0x6081, 0, 54321).ok());
  EXPECT_EQ(od.GetUnsigned(0x6081, 0), 54321u);
  ASSERT_TRUE(client.WriteU8(0x6060, 0, 1).ok());
}

TEST_F(SdoFixture, SegmentedUploadAndDownload) {
  auto r = client.Read(0x1008, 0);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.AsString(), "verge CiA 402 drive emulator");
  const std::string name = "vergence axis, left and right camera (segmented)";
  ASSERT_TRUE(client.Write(0x2000, 0, std::vector<uint8_t>(name.begin(), name.end())).ok());
  EXPECT_EQ(client.Read(0x2000, 0).AsString(), name);
  // Exactly 7 and 14 bytes: segment boundaries.
  for (std::string s : {std::string("1234567"), std::string("12345678901234")}) {
    ASSERT_TRUE(client.Write(0x2000, 0, std::vector<uint8_t>(s.begin(), s.end())).ok());
    EXPECT_EQ(client.Read(0x2000, 0).AsString(), s);
  }
}

TEST_F(SdoFixture, AbortsNameTheReason) {
  auto r = client.Read(0x1234, 0);
  EXPECT_EQ(r.abort_code, co::kAbortNoObject);
  EXPECT_TRUE(r.aborted_by_peer);
  EXPECT_NE(r.error.find("0x06020000"), std::string::npos);
  EXPECT_EQ(client.Read(0x1000, 7).abort_code, co::kAbortNoSubindex);
  EXPECT_EQ(client.WriteU32(0x1000, 0, 1).abort_code, co::kAbortReadOnly);
  EXPECT_EQ(client.WriteU16(0x6081, 0, 1).abort_code, co::kAbortLengthLow);
  EXPECT_EQ(client.WriteU8(0x6060, 0, 3).abort_code, co::kAbortValueRange);
  EXPECT_EQ(od.GetUnsigned(0x6060, 0), 0u);
  EXPECT_EQ(client.counters().aborts_received, 5u);
}

TEST_F(SdoFixture, TimeoutWhenServerSilent) {
  server_bus->OnFrame(nullptr);
  const double t0 = loop->Now();
  auto r = client.Read(0x1000, 0);
  EXPECT_EQ(r.abort_code, co::kAbortTimeout);
  EXPECT_NEAR(loop->Now() - t0, 0.2, 0.01);
  EXPECT_EQ(client.counters().timeouts, 1u);
  // The client stays usable.
  server_bus->OnFrame([this](const CanFrame& f) { server.HandleFrame(f); });
  EXPECT_TRUE(client.Read(0x1000, 0).ok());
}

TEST_F(SdoFixture, ServerAbortsToggleErrorAndGarbage) {
  std::vector<CanFrame> responses;
  raw->OnFrame([&](const CanFrame& f) {
    if (f.id == 0x585) responses.push_back(f);
  });
  // Initiate a segmented download, then send a segment with the wrong toggle.
  raw->Send(CanFrame::Make(0x605, {0x21, 0x00, 0x20, 0x00, 10, 0, 0, 0}));
  loop->RunFor(0.01);
  raw->Send(CanFrame::Make(0x605, {0x10, 'a', 'b', 'c', 'd', 'e', 'f', 'g'}));
  loop->RunFor(0.01);
  ASSERT_EQ(responses.size(), 2u);
  EXPECT_EQ(responses[1].data[0], 0x80);
  EXPECT_EQ(co::GetU32(&responses[1].data[4]), co::kAbortToggle);
  // Wrong length and an unknown command specifier.
  raw->Send(CanFrame::Make(0x605, {0x40, 0x00, 0x10}));
  raw->Send(CanFrame::Make(0x605, {0xE0, 0, 0, 0, 0, 0, 0, 0}));
  loop->RunFor(0.01);
  EXPECT_EQ(server.counters().malformed, 3u);
  ASSERT_EQ(responses.size(), 3u);
  EXPECT_EQ(co::GetU32(&responses[2].data[4]), co::kAbortCommand);
  // The server still answers.
  EXPECT_TRUE(client.Read(0x1000, 0).ok());
}

TEST_F(SdoFixture, ClientCountsMalformedResponses) {
  // A bogus server answer on 0x585 while no transfer is under way, then one of the wrong length.
  raw->Send(CanFrame::Make(0x585, {0x43, 0, 0x10, 0, 1, 2, 3, 4}));
  raw->Send(CanFrame::Make(0x585, {0x43}));
  loop->RunFor(0.01);
  EXPECT_EQ(client.counters().unexpected, 1u);
  EXPECT_EQ(client.counters().malformed, 1u);
  EXPECT_TRUE(client.Read(0x1000, 0).ok());
}

TEST_F(SdoFixture, ClientAbortsToggleErrorFromServer) {
  // A fake server on node 6 that answers upload segments with a stuck toggle bit.
  SdoClient c6(*loop, [this](const CanFrame& f) { return client_bus->Send(f); }, 6, 0.2);
  client_bus->OnFrame([&](const CanFrame& f) { c6.HandleFrame(f); });
  raw->OnFrame([&](const CanFrame& f) {
    if (f.id != 0x606) return;
    if (f.data[0] == 0x40) raw->Send(CanFrame::Make(0x586, {0x41, 0x08, 0x10, 0, 20, 0, 0, 0}));
    if ((f.data[0] & 0xE0) == 0x60) raw->Send(CanFrame::Make(0x586, {0x00, 'a', 'b', 'c', 'd', 'e', 'f', 'g'}));
  });
  auto r = c6.Read(0x1008, 0);
  EXPECT_EQ(r.abort_code, co::kAbortToggle);
  EXPECT_FALSE(r.aborted_by_peer);
}

}  // namespace
}  // namespace verge::can
