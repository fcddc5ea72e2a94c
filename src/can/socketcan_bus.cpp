#include "can/socketcan_bus.h"

#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "can/can_netlink.h"
#include "common/error.h"
#include "common/log.h"

namespace verge::can {

SocketCanBus::SocketCanBus(EventLoop& loop, const std::string& ifname) : loop_(loop), ifname_(ifname) {
  if (ifname.empty() || ifname.size() >= IFNAMSIZ) throw InputError("socketcan:" + ifname, "not a valid interface name");
  fd_ = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd_ < 0) {
    const int e = errno;
    throw std::runtime_error("socketcan:" + ifname + ": cannot open a CAN socket: " + std::strerror(e) +
                             (e == EAFNOSUPPORT ? " (this kernel has no CAN support; use udp: or the qemu test)" : ""));
  }
  const unsigned idx = ::if_nametoindex(ifname.c_str());
  if (!idx) {
    ::close(fd_);
    throw InputError("socketcan:" + ifname, "no such network interface");
  }
  can_err_mask_t err_mask = CAN_ERR_MASK;
  ::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err_mask, sizeof err_mask);
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = static_cast<int>(idx);
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) < 0) {
    const int e = errno;
    ::close(fd_);
    throw std::runtime_error("socketcan:" + ifname + ": bind: " + std::strerror(e));
  }
  loop_.WatchFd(fd_, [this] { OnReadable(); });
}

SocketCanBus::~SocketCanBus() {
  if (fd_ >= 0) {
    loop_.UnwatchFd(fd_);
    ::close(fd_);
  }
}

CanFrame SocketCanBus::FromKernel(const struct can_frame& cf) {
  CanFrame f;
  f.error = cf.can_id & CAN_ERR_FLAG;
  f.extended = !f.error && (cf.can_id & CAN_EFF_FLAG);
  f.rtr = !f.error && (cf.can_id & CAN_RTR_FLAG);
  f.id = f.error ? (cf.can_id & CAN_ERR_MASK) : f.extended ? (cf.can_id & CAN_EFF_MASK) : (cf.can_id & CAN_SFF_MASK);
  f.dlc = cf.len > 8 ? 8 : cf.len;
  std::memcpy(f.data.data(), cf.data, 8);
  return f;
}

void SocketCanBus::ToKernel(const CanFrame& f, struct can_frame* cf) {
  std::memset(cf, 0, sizeof *cf);
  cf->can_id = f.id | (f.extended ? CAN_EFF_FLAG : 0) | (f.rtr ? CAN_RTR_FLAG : 0);
  cf->len = f.dlc;
  if (!f.rtr) std::memcpy(cf->data, f.data.data(), f.dlc);
}

bool SocketCanBus::Send(const CanFrame& frame) {
  if (!AdmitForSend(frame)) return false;
  can_frame cf;
  ToKernel(frame, &cf);
  const ssize_t n = ::write(fd_, &cf, sizeof cf);
  if (n != static_cast<ssize_t>(sizeof cf)) {
    ++stats_.tx_refused;
    const int e = errno;
    if (WarnWorthyTx(e)) log::Get("can")->warn("{}: send failed: {}", ifname_, std::strerror(e));
    if (e == ENETDOWN) SetState(BusState::kBusOff);
    return false;
  }
  ++stats_.tx_frames;
  return true;
}

bool SocketCanBus::WarnWorthyTx(int) { return stats_.tx_refused <= 5; }

void SocketCanBus::OnReadable() {
  for (int i = 0; i < 256; ++i) {
    can_frame cf;
    const ssize_t n = ::read(fd_, &cf, sizeof cf);
    if (n < 0) {
      if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) {
        log::Get("can")->warn("{}: read failed: {}", ifname_, std::strerror(errno));
        if (errno == ENETDOWN) SetState(BusState::kBusOff);
      }
      return;
    }
    if (n != static_cast<ssize_t>(sizeof cf) || cf.len > 8) {
      ++stats_.rx_malformed;
      continue;
    }
    CanFrame f = FromKernel(cf);
    f.timestamp_s = loop_.Now();
    DeliverReceived(f);
  }
}

bool SocketCanBus::Restart() {
  const std::string err = netlink::RestartCan(ifname_);
  if (err.find("Invalid argument") != std::string::npos) {
    // restart-ms is set (or the interface is down): the kernel restarts the
    // controller itself and reports it with CAN_ERR_RESTARTED.
    log::Get("can")->info("{}: automatic restart (restart-ms) handles bus-off", ifname_);
    return true;
  }
  if (!err.empty()) {
    log::Get("can")->warn("{}: restart failed: {}", ifname_, err);
    return false;
  }
  return true;
}

void SocketCanBus::SetFilters(std::vector<CanFilter> filters) {
  std::vector<can_filter> k;
  for (const auto& f : filters) {
    can_filter cf;
    cf.can_id = f.id | (f.extended ? CAN_EFF_FLAG : 0);
    cf.can_mask = f.mask | CAN_EFF_FLAG;
    k.push_back(cf);
  }
  if (k.empty()) {
    can_filter all{0, 0};
    k.push_back(all);
  }
  ::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, k.data(), static_cast<socklen_t>(k.size() * sizeof(can_filter)));
  CanBus::SetFilters(std::move(filters));
}

}  // namespace verge::can
