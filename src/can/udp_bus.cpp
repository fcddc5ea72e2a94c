#include "can/udp_bus.h"

#include <arpa/inet.h>
#include <linux/can.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "can/canopen.h"
#include "common/error.h"
#include "common/log.h"

namespace verge::can {

namespace {
constexpr uint8_t kVersion = 2, kOpData = 0;
constexpr size_t kHeader = 5;
}  // namespace

std::vector<uint8_t> UdpCanBus::Encode(const std::vector<CanFrame>& frames, uint8_t seq) {
  std::vector<uint8_t> out = {kVersion, kOpData, seq, static_cast<uint8_t>(frames.size() >> 8),
                              static_cast<uint8_t>(frames.size())};
  for (const auto& f : frames) {
    const uint32_t id = f.error ? ((f.id & CAN_ERR_MASK) | CAN_ERR_FLAG)
                                : (f.id | (f.extended ? CAN_EFF_FLAG : 0) | (f.rtr ? CAN_RTR_FLAG : 0));
    out.push_back(static_cast<uint8_t>(id >> 24));
    out.push_back(static_cast<uint8_t>(id >> 16));
    out.push_back(static_cast<uint8_t>(id >> 8));
    out.push_back(static_cast<uint8_t>(id));
    out.push_back(f.dlc);
    if (!f.rtr) out.insert(out.end(), f.data.begin(), f.data.begin() + f.dlc);
  }
  return out;
}

std::optional<std::vector<CanFrame>> UdpCanBus::Decode(const uint8_t* d, size_t len, std::string* problem) {
  auto fail = [&](const std::string& why) -> std::optional<std::vector<CanFrame>> {
    if (problem) *problem = why;
    return std::nullopt;
  };
  if (len < kHeader) return fail("packet of " + std::to_string(len) + " bytes is shorter than the 5-byte header");
  if (d[0] != kVersion) return fail("protocol version " + std::to_string(d[0]) + " (expected 2)");
  if (d[1] != kOpData) return fail("op code " + std::to_string(d[1]) + " is not DATA (0)");
  const size_t count = static_cast<size_t>(d[3]) << 8 | d[4];
  std::vector<CanFrame> frames;
  size_t pos = kHeader;
  for (size_t i = 0; i < count; ++i) {
    if (pos + 5 > len) return fail("frame " + std::to_string(i) + " of " + std::to_string(count) + " is truncated");
    const uint32_t id = static_cast<uint32_t>(d[pos]) << 24 | static_cast<uint32_t>(d[pos + 1]) << 16 |
                        static_cast<uint32_t>(d[pos + 2]) << 8 | d[pos + 3];
    const uint8_t dlc = d[pos + 4];
    pos += 5;
    if (dlc & 0x80) return fail("CAN FD frames are not supported");
    if (dlc > 8) return fail("frame " + std::to_string(i) + " has length " + std::to_string(dlc));
    CanFrame f;
    f.error = id & CAN_ERR_FLAG;
    f.extended = !f.error && (id & CAN_EFF_FLAG);
    f.rtr = !f.error && (id & CAN_RTR_FLAG);
    f.id = f.error ? (id & CAN_ERR_MASK) : f.extended ? (id & CAN_EFF_MASK) : (id & CAN_SFF_MASK);
    if (!f.error && !f.extended && (id & CAN_EFF_MASK) > CAN_SFF_MASK) {
      return fail("frame " + std::to_string(i) + ": 11-bit identifier out of range");
    }
    f.dlc = dlc;
    if (!f.rtr) {
      if (pos + dlc > len) return fail("frame " + std::to_string(i) + " data is truncated");
      std::memcpy(f.data.data(), d + pos, dlc);
      pos += dlc;
    }
    frames.push_back(f);
  }
  if (pos != len) return fail(std::to_string(len - pos) + " bytes after the last frame");
  return frames;
}

UdpCanBus::UdpCanBus(EventLoop& loop, const std::string& host, uint16_t local_port, uint16_t remote_port,
                     uint16_t monitor_port)
    : loop_(loop), remote_port_(remote_port), monitor_port_(monitor_port) {
  std::string spec = "udp:" + host + ":" + std::to_string(local_port) + ":" + std::to_string(remote_port);
  if (monitor_port) spec += ",monitor=" + std::to_string(monitor_port);
  name_ = "udp:" + std::to_string(local_port);
  if (local_port == 0 || remote_port == 0) throw InputError(spec, "ports must be in 1..65535");
  if (monitor_port == local_port || (monitor_port && monitor_port == remote_port)) {
    throw InputError(spec, "the monitor port must differ from the two ends' ports");
  }
  Bind(host, local_port, spec);
  if (monitor_port) {
    monitor_fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    if (monitor_fd_ < 0) {
      const int e = errno;
      loop_.UnwatchFd(fd_);
      ::close(fd_);
      throw std::runtime_error(spec + ": monitor socket: " + std::strerror(e));
    }
  }
}

UdpCanBus::UdpCanBus(EventLoop& loop, const std::string& host, uint16_t local_port) : loop_(loop), listen_only_(true) {
  const std::string spec = "udp-monitor:" + host + ":" + std::to_string(local_port);
  name_ = "udp-monitor:" + std::to_string(local_port);
  if (local_port == 0) throw InputError(spec, "the port must be in 1..65535");
  Bind(host, local_port, spec);
  // A recorder on a busy host may be descheduled for a while: room for about
  // 4 MB of copies (one datagram per frame) rather than the default ~200 KB.
  // SO_RCVBUFFORCE passes net.core.rmem_max where permitted (CAP_NET_ADMIN).
  const int bytes = 4 << 20;
  if (::setsockopt(fd_, SOL_SOCKET, SO_RCVBUFFORCE, &bytes, sizeof bytes) != 0) {
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &bytes, sizeof bytes);
  }
}

std::unique_ptr<UdpCanBus> UdpCanBus::ListenOnly(EventLoop& loop, const std::string& host, uint16_t port) {
  return std::unique_ptr<UdpCanBus>(new UdpCanBus(loop, host, port));
}

void UdpCanBus::Bind(const std::string& host, uint16_t local_port, const std::string& spec) {
  in_addr a{};
  if (::inet_pton(AF_INET, host.c_str(), &a) != 1) throw InputError(spec, "'" + host + "' is not an IPv4 address");
  if ((ntohl(a.s_addr) >> 24) != 127) {
    throw InputError(spec, "CAN over UDP stays on this host: use a 127.x.x.x address");
  }
  remote_addr_ = a.s_addr;
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::runtime_error(spec + ": socket: " + std::strerror(errno));
  sockaddr_in sa{};
  sa.sin_family = AF_INET;
  sa.sin_addr = a;
  sa.sin_port = htons(local_port);
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&sa), sizeof sa) < 0) {
    const int e = errno;
    ::close(fd_);
    fd_ = -1;
    throw InputError(spec, std::string("cannot bind the local port: ") + std::strerror(e));
  }
  loop_.WatchFd(fd_, [this] { OnReadable(); });
}

UdpCanBus::~UdpCanBus() {
  if (fd_ >= 0) {
    loop_.UnwatchFd(fd_);
    ::close(fd_);
  }
  if (monitor_fd_ >= 0) ::close(monitor_fd_);
}

bool UdpCanBus::Send(const CanFrame& frame) {
  if (listen_only_) {
    ++stats_.tx_refused;
    log::Get("can")->debug("{}: listen-only, frame {} not sent", name_, ToCandumpCompact(frame));
    return false;
  }
  if (!AdmitForSend(frame)) return false;
  const auto pkt = Encode({frame}, seq_++);
  sockaddr_in sa{};
  sa.sin_family = AF_INET;
  sa.sin_addr.s_addr = remote_addr_;
  sa.sin_port = htons(remote_port_);
  const ssize_t n = ::sendto(fd_, pkt.data(), pkt.size(), 0, reinterpret_cast<sockaddr*>(&sa), sizeof sa);
  if (n != static_cast<ssize_t>(pkt.size())) {
    // ECONNREFUSED: nobody listens on the remote port yet; like a bus with no other node.
    ++stats_.tx_refused;
    return errno == ECONNREFUSED;
  }
  ++stats_.tx_frames;
  if (monitor_fd_ >= 0) {
    // The copy for listeners. Its own socket: an ICMP "port unreachable"
    // (nobody listening) is reported on this socket, never on the link's.
    const auto copy = Encode({frame}, monitor_seq_++);
    sa.sin_port = htons(monitor_port_);
    for (int attempt = 0; attempt < 2; ++attempt) {
      if (::sendto(monitor_fd_, copy.data(), copy.size(), 0, reinterpret_cast<sockaddr*>(&sa), sizeof sa) >= 0) break;
      if (errno != ECONNREFUSED) break;  // a pending error of an earlier copy: reported once, then cleared
    }
  }
  return true;
}

void UdpCanBus::OnReadable() {
  for (int i = 0; i < 256; ++i) {
    uint8_t buf[2048];
    sockaddr_in from{};
    socklen_t fl = sizeof from;
    const ssize_t n = ::recvfrom(fd_, buf, sizeof buf, 0, reinterpret_cast<sockaddr*>(&from), &fl);
    if (n < 0) return;  // EAGAIN, or ECONNREFUSED from an earlier send
    const bool from_loopback = (ntohl(from.sin_addr.s_addr) >> 24) == 127;
    if (listen_only_ ? !from_loopback : (from.sin_addr.s_addr != remote_addr_ || ntohs(from.sin_port) != remote_port_)) {
      ++stats_.rx_malformed;
      continue;
    }
    std::string problem;
    auto frames = Decode(buf, static_cast<size_t>(n), &problem);
    if (!frames) {
      ++stats_.rx_malformed;
      log::Get("can")->log(co::WarnWorthy(stats_.rx_malformed) ? spdlog::level::warn : spdlog::level::debug,
                           "{}: dropped a malformed packet: {}", name_, problem);
      continue;
    }
    for (auto& f : *frames) {
      f.timestamp_s = loop_.Now();
      DeliverReceived(f);
    }
  }
}

}  // namespace verge::can
