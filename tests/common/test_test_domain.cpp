// TestDomain(): one domain for the whole process, in 1..230, whose lock the
// process holds, so that another process (another open of the lock file)
// cannot take it while this one runs. The shell twin and the release at
// exit: tests/support/test_test_domain.sh.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <string>

#include <gtest/gtest.h>

#include "support/test_domain.h"

namespace verge::testing {
namespace {

TEST(TestDomain, HeldForTheProcessAndRefusedToOthers) {
  const int d = TestDomain();
  EXPECT_EQ(TestDomain(), d);
  EXPECT_GE(d, 1);
  EXPECT_LE(d, 230);
  const std::string path = std::string(kTestDomainLockDir) + "/" + std::to_string(d) + ".lock";
  const int fd = ::open(path.c_str(), O_RDWR | O_CLOEXEC);
  ASSERT_GE(fd, 0) << path;
  // A second open file description conflicts with the held lock, as another
  // process's would.
  EXPECT_EQ(::flock(fd, LOCK_EX | LOCK_NB), -1);
  EXPECT_EQ(errno, EWOULDBLOCK);
  ::close(fd);
}

}  // namespace
}  // namespace verge::testing
