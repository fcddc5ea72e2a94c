// Reading the scheduler's frame log in the multi-process tests
// (tests/scheduler_process, tests/deploy): a task's plan in a frame. Needs
// verge_scheduler. In verge::sched, beside FrameRecord, so that a call finds
// them by argument from any namespace.
#pragma once

#include <string>

#include "scheduler/frame_log.h"

namespace verge::sched {

// `task`'s plan in frame `f`, or nullptr when the frame does not plan it.
inline const TaskPlan* PlanOf(const FrameRecord& f, const std::string& task) {
  for (const auto& tp : f.tasks)
    if (tp.task == task) return &tp;
  return nullptr;
}

// The cycles `task` was given in frame `f` (0 when it was not planned).
inline int CyclesOf(const FrameRecord& f, const std::string& task) {
  const TaskPlan* tp = PlanOf(f, task);
  return tp ? tp->cycles : 0;
}

}  // namespace verge::sched
