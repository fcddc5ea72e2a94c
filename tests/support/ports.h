// UDP ports for the tests' CAN-over-UDP links, taken from the kernel (bind to
// port 0 on 127.0.0.1) rather than computed: a computed port may be in use
// (Linux's ephemeral range, Fast DDS's ports of a high domain, another test).
// The port is free when returned, then closed: the process that binds it
// next is the one the test starts (a small window another process could take
// it in; the kernel hands out ephemeral ports in a spread, not in order).
#pragma once

#include <cstdint>
#include <vector>

namespace verge::testing {

// One free UDP port on 127.0.0.1.
uint16_t FreeUdpPort();
// `n` different free UDP ports (all bound at once, then closed): e.g. the
// local, remote and monitor ports of udp:127.0.0.1:<local>:<remote>,monitor=<port>,
// which may be any three ports.
std::vector<uint16_t> FreeUdpPorts(int n);
// The first of `n` consecutive free UDP ports, for a spec that implies the
// next port (udp:127.0.0.1:<local> talks to <local + 1>).
uint16_t FreeConsecutiveUdpPorts(int n);

}  // namespace verge::testing
