#include "common/event_loop.h"

#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <cmath>
#include <stdexcept>

namespace verge {

std::unique_ptr<EventLoop> EventLoop::MakeVirtual() {
  return std::unique_ptr<EventLoop>(new EventLoop(std::make_unique<VirtualClock>()));
}

std::unique_ptr<EventLoop> EventLoop::MakeReal(double time_scale) {
  return std::unique_ptr<EventLoop>(new EventLoop(std::make_unique<RealClock>(time_scale)));
}

EventLoop::EventLoop(std::unique_ptr<Clock> clock) : clock_(std::move(clock)) {
  wake_fd_ = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  if (wake_fd_ < 0) throw std::runtime_error("EventLoop: eventfd failed");
}

EventLoop::~EventLoop() {
  if (wake_fd_ >= 0) ::close(wake_fd_);
}

EventLoop::TimerId EventLoop::CallAt(double t_s, Task task) {
  if (std::isnan(t_s)) throw std::invalid_argument("EventLoop::CallAt: NaN time");
  const TimerId id = next_id_++;
  timers_.emplace(std::make_pair(t_s, id), std::move(task));
  timer_time_[id] = t_s;
  return id;
}

void EventLoop::Cancel(TimerId id) {
  auto it = timer_time_.find(id);
  if (it == timer_time_.end()) return;
  timers_.erase({it->second, id});
  timer_time_.erase(it);
}

void EventLoop::Post(Task task) {
  {
    std::lock_guard lock(posted_mutex_);
    posted_.push_back(std::move(task));
  }
  const uint64_t one = 1;
  [[maybe_unused]] ssize_t n = ::write(wake_fd_, &one, sizeof(one));
}

void EventLoop::Stop() {
  Post([this] { stop_requested_ = true; });
}

void EventLoop::WatchFd(int fd, Task on_readable) { fds_[fd] = std::make_shared<Task>(std::move(on_readable)); }

void EventLoop::UnwatchFd(int fd) { fds_.erase(fd); }

void EventLoop::RunPosted() {
  std::vector<Task> batch;
  {
    std::lock_guard lock(posted_mutex_);
    batch.swap(posted_);
  }
  for (auto& t : batch) t();
}

double EventLoop::NextTimerTime() const { return timers_.empty() ? kForever : timers_.begin()->first.first; }

int EventLoop::RunDueTimers() {
  int ran = 0;
  const double now = Now();
  while (!timers_.empty() && timers_.begin()->first.first <= now) {
    auto node = timers_.extract(timers_.begin());
    timer_time_.erase(node.key().second);
    node.mapped()();
    ++ran;
  }
  return ran;
}

void EventLoop::WaitIo(double until_s) {
  std::vector<pollfd> pfds;
  pfds.push_back({wake_fd_, POLLIN, 0});
  for (auto& [fd, _] : fds_) pfds.push_back({fd, POLLIN, 0});
  timespec ts{0, 0};
  timespec* timeout = nullptr;
  if (!is_virtual() && std::isfinite(until_s)) {
    const auto wall = static_cast<const RealClock&>(*clock_).ToWall(until_s - Now());
    ts.tv_sec = wall.count() / 1000000000;
    ts.tv_nsec = wall.count() % 1000000000;
    timeout = &ts;
  } else if (is_virtual()) {
    timeout = &ts;  // virtual time never waits for I/O
  }
  int n = ::ppoll(pfds.data(), pfds.size(), timeout, nullptr);
  if (n <= 0) return;
  if (pfds[0].revents & POLLIN) {
    uint64_t v;
    [[maybe_unused]] ssize_t r = ::read(wake_fd_, &v, sizeof(v));
  }
  for (size_t i = 1; i < pfds.size(); ++i) {
    if (!(pfds[i].revents & (POLLIN | POLLERR | POLLHUP))) continue;
    auto it = fds_.find(pfds[i].fd);
    if (it == fds_.end()) continue;
    auto cb = it->second;  // keep alive even if the callback unwatches itself
    (*cb)();
  }
}

bool EventLoop::RunUntil(const std::function<bool()>& done, double deadline_s) {
  stop_requested_ = false;
  for (;;) {
    RunPosted();
    if (!fds_.empty() && is_virtual()) WaitIo(0);
    RunDueTimers();
    if (done()) return true;
    if (stop_requested_) return done();
    if (is_virtual()) {
      RunPosted();
      if (done()) return true;
      const double next = NextTimerTime();
      if (next > deadline_s || !std::isfinite(next)) {
        if (std::isfinite(deadline_s)) static_cast<VirtualClock&>(*clock_).AdvanceTo(deadline_s);
        return done();
      }
      static_cast<VirtualClock&>(*clock_).AdvanceTo(next);
    } else {
      if (Now() >= deadline_s) return done();
      WaitIo(std::min(NextTimerTime(), deadline_s));
    }
  }
}

void EventLoop::RunFor(double dt_s) {
  const double end = Now() + dt_s;
  RunUntil([] { return false; }, end);
}

void EventLoop::Run() { RunUntil([] { return false; }, kForever); }

}  // namespace verge
