// rtnetlink for CAN interfaces: what `ip link add dev vcan0 type vcan` and
// `ip link set can0 type can bitrate 500000 restart-ms 100` do, for places
// where iproute2 is missing or too small (busybox `ip` cannot set CAN
// parameters): the real-kernel test's init, and SocketCanBus::Restart().
// All need CAP_NET_ADMIN. Every function returns "" on success or a message.
#pragma once

#include <cstdint>
#include <string>

namespace verge::can::netlink {

std::string AddVcan(const std::string& ifname);
std::string SetLinkUp(const std::string& ifname, bool up);
// Bitrate (bit/s, the kernel computes the bit timing) and restart-ms (0: no automatic restart).
std::string SetCanBitrate(const std::string& ifname, uint32_t bitrate, uint32_t restart_ms);
// Restarts a controller in bus-off (IFLA_CAN_RESTART).
std::string RestartCan(const std::string& ifname);

}  // namespace verge::can::netlink
