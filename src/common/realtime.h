// Real-time scheduling for a component process (field runs on a real head).
//
// A component's latency path (grant received -> first motor set-point) is a
// chain of thread hand-offs: the DDS receive thread, the event loop, the CAN
// transport. Under the default scheduler (SCHED_OTHER) every hand-off waits for
// a core behind whatever else runs; on the 2-core development host a single
// timer wake-up has a p99 of ~0.5 ms and a tail of several ms (cyclictest,
// docs/BENCHMARKS.md). With SCHED_FIFO the process' threads preempt ordinary
// work and the chain's p99 falls below 0.5 ms.
//
// ApplyRealtime() is called first thing in main, before any thread starts, so
// that every thread created later (Fast DDS's, the CAN receiver's) inherits
// the policy. Failing to get it (no CAP_SYS_NICE, RLIMIT_RTPRIO, a container
// without it) is not fatal: the process runs on the default scheduler and says
// so once, at warn level, naming the reason.
#pragma once

#include <string>

namespace verge {

struct RealtimeConfig {
  int priority = 0;          // SCHED_FIFO priority 1..99 for every thread; 0 = the default scheduler
  bool lock_memory = false;  // mlockall(MCL_CURRENT | MCL_FUTURE): no page faults on the latency path
};

// Checks the ranges; throws InputError naming `where`.
void ValidateRealtimeConfig(const RealtimeConfig& c, const std::string& where);

// Applies `c` to the calling process. With a priority it also asks the kernel
// (/dev/cpu_dma_latency = 0, held open) to keep cores out of deep idle states. Returns a one-line description of what is
// in force ("SCHED_FIFO 50, memory locked", "default scheduler: <why>").
std::string ApplyRealtime(const RealtimeConfig& c);

}  // namespace verge
