#include "can/can_netlink.h"

#include <linux/can/netlink.h>
#include <linux/if_link.h>
#include <linux/netlink.h>
#include <linux/rtnetlink.h>
#include <net/if.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <vector>

namespace verge::can::netlink {
namespace {

class Message {
 public:
  Message(uint16_t type, uint16_t flags, int ifindex, uint32_t ifi_flags = 0, uint32_t ifi_change = 0) {
    buf_.resize(NLMSG_SPACE(sizeof(ifinfomsg)));
    auto* nh = header();
    nh->nlmsg_len = NLMSG_LENGTH(sizeof(ifinfomsg));
    nh->nlmsg_type = type;
    nh->nlmsg_flags = static_cast<uint16_t>(NLM_F_REQUEST | NLM_F_ACK | flags);
    nh->nlmsg_seq = 1;
    auto* ifi = static_cast<ifinfomsg*>(NLMSG_DATA(nh));
    ifi->ifi_family = AF_UNSPEC;
    ifi->ifi_index = ifindex;
    ifi->ifi_flags = ifi_flags;
    ifi->ifi_change = ifi_change;
  }
  // Appends an attribute; returns its offset (for nesting).
  size_t Put(uint16_t type, const void* data, size_t len) {
    const size_t off = NLMSG_ALIGN(header()->nlmsg_len);
    buf_.resize(off + RTA_SPACE(len));
    auto* rta = reinterpret_cast<rtattr*>(buf_.data() + off);
    rta->rta_type = type;
    rta->rta_len = static_cast<uint16_t>(RTA_LENGTH(len));
    if (len) std::memcpy(RTA_DATA(rta), data, len);
    header()->nlmsg_len = static_cast<uint32_t>(off + RTA_ALIGN(rta->rta_len));
    return off;
  }
  size_t Begin(uint16_t type) { return Put(type, nullptr, 0); }
  void End(size_t off) {
    auto* rta = reinterpret_cast<rtattr*>(buf_.data() + off);
    rta->rta_len = static_cast<uint16_t>(header()->nlmsg_len - off);
  }
  nlmsghdr* header() { return reinterpret_cast<nlmsghdr*>(buf_.data()); }
  std::string Transact(const std::string& what) {
    const int fd = ::socket(AF_NETLINK, SOCK_RAW | SOCK_CLOEXEC, NETLINK_ROUTE);
    if (fd < 0) return what + ": netlink socket: " + std::strerror(errno);
    sockaddr_nl sa{};
    sa.nl_family = AF_NETLINK;
    std::string result;
    if (::sendto(fd, buf_.data(), header()->nlmsg_len, 0, reinterpret_cast<sockaddr*>(&sa), sizeof sa) < 0) {
      result = what + ": netlink send: " + std::strerror(errno);
    } else {
      pollfd p{fd, POLLIN, 0};
      if (::poll(&p, 1, 2000) <= 0) {
        result = what + ": no netlink answer within 2 s";
      } else {
        char reply[8192];
        const ssize_t n = ::recv(fd, reply, sizeof reply, 0);
        if (n < static_cast<ssize_t>(sizeof(nlmsghdr))) {
          result = what + ": short netlink answer";
        } else {
          auto* nh = reinterpret_cast<nlmsghdr*>(reply);
          if (nh->nlmsg_type == NLMSG_ERROR) {
            auto* err = static_cast<nlmsgerr*>(NLMSG_DATA(nh));
            if (err->error) result = what + ": " + std::strerror(-err->error);
          }
        }
      }
    }
    ::close(fd);
    return result;
  }

 private:
  std::vector<char> buf_;
};

int Index(const std::string& ifname) { return static_cast<int>(::if_nametoindex(ifname.c_str())); }

// An RTM_NEWLINK on the CAN interface ifname whose IFLA_INFO_DATA holds the
// attributes put_data puts; "" or the error, named by what.
template <class PutData>
std::string ChangeCanLink(const std::string& ifname, const std::string& what, PutData put_data) {
  const int idx = Index(ifname);
  if (!idx) return ifname + ": no such interface";
  Message m(RTM_NEWLINK, 0, idx);
  const size_t info = m.Begin(IFLA_LINKINFO);
  m.Put(IFLA_INFO_KIND, "can", 3);
  const size_t data = m.Begin(IFLA_INFO_DATA);
  put_data(m);
  m.End(data);
  m.End(info);
  return m.Transact(what);
}

}  // namespace

std::string AddVcan(const std::string& ifname) {
  Message m(RTM_NEWLINK, NLM_F_CREATE | NLM_F_EXCL, 0);
  m.Put(IFLA_IFNAME, ifname.c_str(), ifname.size() + 1);
  const size_t info = m.Begin(IFLA_LINKINFO);
  m.Put(IFLA_INFO_KIND, "vcan", 4);
  m.End(info);
  return m.Transact("add vcan " + ifname);
}

std::string SetLinkUp(const std::string& ifname, bool up) {
  const int idx = Index(ifname);
  if (!idx) return ifname + ": no such interface";
  Message m(RTM_NEWLINK, 0, idx, up ? IFF_UP : 0, IFF_UP);
  return m.Transact(std::string("set ") + ifname + (up ? " up" : " down"));
}

std::string SetCanBitrate(const std::string& ifname, uint32_t bitrate, uint32_t restart_ms) {
  return ChangeCanLink(ifname, "set " + ifname + " bitrate " + std::to_string(bitrate), [&](Message& m) {
    can_bittiming bt{};
    bt.bitrate = bitrate;
    m.Put(IFLA_CAN_BITTIMING, &bt, sizeof bt);
    m.Put(IFLA_CAN_RESTART_MS, &restart_ms, sizeof restart_ms);
  });
}

std::string RestartCan(const std::string& ifname) {
  return ChangeCanLink(ifname, "restart " + ifname, [](Message& m) {
    const uint32_t one = 1;
    m.Put(IFLA_CAN_RESTART, &one, sizeof one);
  });
}

}  // namespace verge::can::netlink
