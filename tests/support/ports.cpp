#include "support/ports.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace verge::testing {

namespace {

// A UDP socket bound to 127.0.0.1:`port` (0: the kernel's choice), or -1
// when the port is taken; `*bound` gets the port.
int BindUdp(uint16_t port, uint16_t* bound) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) throw std::runtime_error(std::string("socket: ") + std::strerror(errno));
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(port);
  if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    const int e = errno;
    ::close(fd);
    if (port != 0 && e == EADDRINUSE) return -1;
    throw std::runtime_error(std::string("bind 127.0.0.1:") + std::to_string(port) + ": " + std::strerror(e));
  }
  socklen_t len = sizeof a;
  if (::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
    ::close(fd);
    throw std::runtime_error(std::string("getsockname: ") + std::strerror(errno));
  }
  *bound = ntohs(a.sin_port);
  return fd;
}

}  // namespace

uint16_t FreeUdpPort() { return FreeUdpPorts(1).front(); }

std::vector<uint16_t> FreeUdpPorts(int n) {
  std::vector<int> fds;
  std::vector<uint16_t> ports;
  for (int i = 0; i < n; ++i) {
    uint16_t port = 0;
    fds.push_back(BindUdp(0, &port));
    ports.push_back(port);
  }
  for (const int fd : fds) ::close(fd);
  return ports;
}

uint16_t FreeConsecutiveUdpPorts(int n) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    uint16_t base = 0;
    std::vector<int> fds{BindUdp(0, &base)};
    bool all = base + n - 1 <= 65535;
    for (int i = 1; all && i < n; ++i) {
      uint16_t port = 0;
      const int fd = BindUdp(static_cast<uint16_t>(base + i), &port);
      if (fd < 0) all = false;
      else fds.push_back(fd);
    }
    for (const int fd : fds) ::close(fd);
    if (all) return base;
  }
  throw std::runtime_error("no " + std::to_string(n) + " consecutive free UDP ports in 100 attempts");
}

}  // namespace verge::testing
