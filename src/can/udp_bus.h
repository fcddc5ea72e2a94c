// CAN over UDP between processes on this host, in cannelloni's packet
// layout (version 2, docs/CAN.md): a 5-byte header (version 2, op code 0 =
// DATA, sequence number, frame count as big-endian u16), then per frame the
// Linux can_id as big-endian u32 (CAN_EFF_FLAG / CAN_RTR_FLAG / CAN_ERR_FLAG
// bits included), one length byte, and the data bytes (none for remote
// requests). Each Send() is one packet; received packets may hold many frames.
//
// Point to point like cannelloni: bind 127.0.0.1:<local>, send to
// 127.0.0.1:<remote>. The peer uses the two ports the other way round.
// Packets from any other source, or malformed ones, are counted and dropped.
//
// Monitor port (what a SocketCAN bus gives every listener for free): with
// `monitor_port`, every frame this end sends also goes, as a copy in its own
// packet from a separate socket, to 127.0.0.1:<monitor_port>. When both ends
// name the same monitor port, a listen-only bus bound there (ListenOnly:
// `udp-monitor:127.0.0.1:<port>`, e.g. `verge can dump`) sees the whole
// traffic once, in both directions. Nobody listening costs one lost datagram;
// the link between the two ends is never affected.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "can/can_bus.h"
#include "common/event_loop.h"

namespace verge::can {

class UdpCanBus final : public CanBus {
 public:
  // Throws InputError when the address is not a loopback address or the
  // local port cannot be bound.
  UdpCanBus(EventLoop& loop, const std::string& host, uint16_t local_port, uint16_t remote_port,
            uint16_t monitor_port = 0);
  // A listen-only bus on a monitor port: receives the copies of every end
  // that mirrors to it (any 127.x source); Send() refuses frames.
  static std::unique_ptr<UdpCanBus> ListenOnly(EventLoop& loop, const std::string& host, uint16_t port);
  ~UdpCanBus() override;

  const std::string& name() const override { return name_; }
  bool Send(const CanFrame& frame) override;
  bool Restart() override { return true; }

  // The wire format, for tests and tools.
  static std::vector<uint8_t> Encode(const std::vector<CanFrame>& frames, uint8_t seq);
  // Decodes a packet; std::nullopt and *problem when it is malformed.
  static std::optional<std::vector<CanFrame>> Decode(const uint8_t* data, size_t len, std::string* problem);

 private:
  UdpCanBus(EventLoop& loop, const std::string& host, uint16_t local_port);  // listen-only
  void Bind(const std::string& host, uint16_t local_port, const std::string& spec);
  void OnReadable();

  EventLoop& loop_;
  std::string name_;
  int fd_ = -1;
  uint32_t remote_addr_ = 0;
  uint16_t remote_port_ = 0;
  uint8_t seq_ = 0;
  bool listen_only_ = false;
  int monitor_fd_ = -1;
  uint16_t monitor_port_ = 0;
  uint8_t monitor_seq_ = 0;
};

}  // namespace verge::can
