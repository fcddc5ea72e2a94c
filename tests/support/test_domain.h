// The DDS domain of a test process.
#pragma once

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <string>

namespace verge::testing {

// The folder of the domains' lock files, shared by the C++ tests and the
// shell tests (tests/support/test_domain.sh).
inline const char* kTestDomainLockDir = "/tmp/verge-test-domains";

// Each ctest case is its own process, and concurrent ones must not share a
// DDS domain (1..230; a domain above 232 has no valid UDP ports in Fast
// DDS's port mapping). A domain cannot be asked of the kernel like a port,
// and the pid alone collides (two pids 230 apart, seen in CI), so the
// process takes the first domain from 1 + pid % 230 on whose lock file
// (kTestDomainLockDir/D.lock) it gets an exclusive flock, and keeps it open
// until it exits (close-on-exec: the children it starts are given the domain
// by flag). Falls back to 1 + pid % 230 when no lock can be had. The same
// value for the whole process. Tests whose counts must not mix with another
// test's also name their tasks after the pid (dds::testing::TestTask).
inline int TestDomain() {
  static const int domain = [] {
    const int first = static_cast<int>(::getpid() % 230);
    ::mkdir(kTestDomainLockDir, 01777);
    ::chmod(kTestDomainLockDir, 01777);  // shared by every user's tests
    for (int i = 0; i < 230; ++i) {
      const int d = 1 + (first + i) % 230;
      const std::string path = std::string(kTestDomainLockDir) + "/" + std::to_string(d) + ".lock";
      const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
      if (fd < 0) continue;
      if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return d;  // fd stays open: the lock lasts the process
      ::close(fd);
    }
    return 1 + first;
  }();
  return domain;
}

}  // namespace verge::testing
