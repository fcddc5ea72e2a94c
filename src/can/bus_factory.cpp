#include "can/bus_factory.h"

#include <charconv>

#include "can/socketcan_bus.h"
#include "can/udp_bus.h"
#include "common/error.h"

namespace verge::can {

namespace {
uint16_t Port(const std::string& s, const std::string& spec) {
  int v = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size() || v < 1 || v > 65535) {
    throw InputError(spec, "'" + s + "' is not a port number (1..65535)");
  }
  return static_cast<uint16_t>(v);
}
}  // namespace

std::unique_ptr<CanBus> MakeBus(EventLoop& loop, const std::string& spec) {
  const auto colon = spec.find(':');
  const std::string kind = spec.substr(0, colon);
  const std::string rest = colon == std::string::npos ? "" : spec.substr(colon + 1);
  if (kind == "socketcan") {
    if (rest.empty()) throw InputError(spec, "expected socketcan:<interface>, e.g. socketcan:vcan0");
    return std::make_unique<SocketCanBus>(loop, rest);
  }
  if (kind == "udp-monitor") {
    const size_t c = rest.rfind(':');
    if (c == std::string::npos || c == 0) {
      throw InputError(spec, "expected udp-monitor:<host>:<port>, e.g. udp-monitor:127.0.0.1:29002");
    }
    return UdpCanBus::ListenOnly(loop, rest.substr(0, c), Port(rest.substr(c + 1), spec));
  }
  if (kind == "udp") {
    uint16_t monitor = 0;
    std::string link = rest;
    if (const size_t comma = rest.find(','); comma != std::string::npos) {
      const std::string option = rest.substr(comma + 1);
      if (option.rfind("monitor=", 0) != 0) {
        throw InputError(spec, "unknown option '" + option + "' (udp:<host>:<local>:<remote>,monitor=<port>)");
      }
      monitor = Port(option.substr(8), spec);
      link = rest.substr(0, comma);
    }
    const std::string& rest = link;
    std::vector<std::string> parts;
    size_t start = 0;
    for (;;) {
      const size_t c = rest.find(':', start);
      parts.push_back(rest.substr(start, c - start));
      if (c == std::string::npos) break;
      start = c + 1;
    }
    if (parts.size() != 2 && parts.size() != 3) {
      throw InputError(spec, "expected udp:<host>:<local port>[:<remote port>], e.g. udp:127.0.0.1:20000");
    }
    const uint16_t local = Port(parts[1], spec);
    const uint16_t remote = parts.size() == 3 ? Port(parts[2], spec) : static_cast<uint16_t>(local + 1);
    return std::make_unique<UdpCanBus>(loop, parts[0], local, remote, monitor);
  }
  throw InputError(spec, "unknown CAN transport '" + kind +
                             "' (socketcan:<if>, udp:<host>:<local>[:<remote>][,monitor=<port>], udp-monitor:<host>:<port>)");
}

BusBridge::BusBridge(CanBus& a, CanBus& b) : a_(a), b_(b) {
  a_.OnFrame([this](const CanFrame& f) {
    if (b_.Send(f)) ++forwarded_;
  });
  b_.OnFrame([this](const CanFrame& f) {
    if (a_.Send(f)) ++forwarded_;
  });
}

BusBridge::~BusBridge() {
  a_.OnFrame(nullptr);
  b_.OnFrame(nullptr);
}

}  // namespace verge::can
