// The frame log of the scheduler process (CSV, one row per frame), and its
// reader for `verge experiment --live` and the multi-process tests.
//
//   frame,start_s,policy,plans,predicted_utility,realised_utility,grants,outcomes,
//   requirements,requirements_met,deadline_misses,shortened,decision_us,tasks
//
// deadline_misses: grants planned past their task's deadline, and grants whose
// outcome did not arrive in time (SchedulerConfig::outcome_grace_s; the
// scheduler process logs those as `outcomes_missing`).
// decision_us: the wall-clock time of every plan of the frame, ';'-separated.
// tasks: "name:cycles:realised:condition:weight:utility" per task,
// ';'-separated; realised is the weighted realised utility or '-' when no
// outcome arrived; condition is the planning profile's condition ("" overall);
// weight w and utility U(0)/U(1)/.../U(K) (unweighted, '/'-separated) are what
// the task was planned with at the frame's last plan, so that a report can say
// why it got its cycles (the gain w (U(k) - U(k-1)) of its last cycle against
// that of one more). The reader also takes the older four-part entries.
#pragma once

#include <string>
#include <vector>

#include "scheduler/scheduler_core.h"

namespace verge::sched {

std::string FrameLogHeader();  // with the trailing newline
std::string FrameLogRow(const FrameRecord& f);  // with the trailing newline
// Reads a frame log back (the task plans hold task, cycles, realised,
// condition, weight and utility only). Throws InputError naming the file and line.
std::vector<FrameRecord> ReadFrameLog(const std::string& path);

}  // namespace verge::sched
