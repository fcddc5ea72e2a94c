#include "common/realtime.h"

#include <fcntl.h>
#include <sched.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "common/error.h"
#include "common/log.h"

namespace verge {

void ValidateRealtimeConfig(const RealtimeConfig& c, const std::string& where) {
  if (c.priority < 0 || c.priority > 99) {
    throw InputError(where, "realtime.priority must be 0 (off) or a SCHED_FIFO priority 1..99, got " +
                                std::to_string(c.priority));
  }
}

std::string ApplyRealtime(const RealtimeConfig& c) {
  ValidateRealtimeConfig(c, "realtime");
  std::string what;
  if (c.priority > 0) {
    sched_param param{};
    param.sched_priority = c.priority;
    if (::sched_setscheduler(0, SCHED_FIFO, &param) == 0) {
      what = "SCHED_FIFO " + std::to_string(c.priority);
    } else {
      what = std::string("default scheduler: SCHED_FIFO ") + std::to_string(c.priority) +
             " refused: " + std::strerror(errno);
      log::Get("realtime")->warn("sched_setscheduler SCHED_FIFO priority={} failed: {}; running on the default "
                                 "scheduler (grant latency tails will be longer)",
                                 c.priority, std::strerror(errno));
    }
  } else {
    what = "default scheduler";
  }
  if (c.priority > 0) {
    // PM QoS: no deep idle states while the process runs (what cyclictest does).
    // An idle core (or a VM's halted vCPU) otherwise takes milliseconds to wake
    // for the next grant. The request holds while the descriptor stays open:
    // it is left open for the life of the process.
    const int fd = ::open("/dev/cpu_dma_latency", O_WRONLY | O_CLOEXEC);
    const int32_t zero = 0;
    if (fd >= 0 && ::write(fd, &zero, sizeof zero) == static_cast<ssize_t>(sizeof zero)) {
      what += ", cpu_dma_latency 0";
    } else {
      what += std::string(", cpu_dma_latency not set: ") + std::strerror(errno);
      if (fd >= 0) ::close(fd);
    }
  }
  if (c.lock_memory) {
    if (::mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
      what += ", memory locked";
    } else {
      what += std::string(", memory not locked: ") + std::strerror(errno);
      log::Get("realtime")->warn("mlockall failed: {}; memory stays pageable", std::strerror(errno));
    }
  }
  return what;
}

}  // namespace verge
