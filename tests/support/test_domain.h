// The DDS domain of a test process.
#pragma once

#include <unistd.h>

namespace verge::testing {

// Each ctest case is its own process: a domain from its pid keeps concurrent
// tests apart (1..230; a domain above 232 has no valid UDP ports in Fast
// DDS's port mapping). Unlike ports, a domain cannot be asked of the kernel:
// tests whose counts must not mix with another test's also name their tasks
// after the pid (dds::testing::TestTask).
inline int TestDomain() { return 1 + static_cast<int>(::getpid() % 230); }

}  // namespace verge::testing
