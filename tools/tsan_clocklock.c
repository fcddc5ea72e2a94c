// Preloaded into the ThreadSanitizer run (tools/sanitize.sh thread).
//
// GCC 12's TSan runtime (libtsan.so.2) has no interceptor for
// pthread_mutex_clocklock (glibc 2.30), which libstdc++'s
// timed_mutex::try_lock_until(steady_clock) calls, and Debian's Fast DDS 2.9
// calls it on every take() and write() (max_blocking_time). TSan then never
// sees those acquisitions: it reports "unlock of an unlocked mutex" and, with
// the happens-before edges missing, false data races on everything handed over
// under those mutexes. This definition does the same wait through
// pthread_mutex_timedlock, which TSan intercepts, so the locking is seen.
#define _GNU_SOURCE
#include <errno.h>
#include <pthread.h>
#include <time.h>

int pthread_mutex_clocklock(pthread_mutex_t* mutex, clockid_t clock, const struct timespec* abstime) {
  if (clock == CLOCK_REALTIME) return pthread_mutex_timedlock(mutex, abstime);
  if (clock != CLOCK_MONOTONIC) return EINVAL;
  struct timespec now_mono, now_real, deadline;
  clock_gettime(CLOCK_MONOTONIC, &now_mono);
  clock_gettime(CLOCK_REALTIME, &now_real);
  // The same remaining time, as a CLOCK_REALTIME deadline.
  long long ns = (abstime->tv_sec - now_mono.tv_sec) * 1000000000LL + (abstime->tv_nsec - now_mono.tv_nsec);
  if (ns < 0) ns = 0;
  ns += now_real.tv_nsec;
  deadline.tv_sec = now_real.tv_sec + (time_t)(ns / 1000000000LL);
  deadline.tv_nsec = (long)(ns % 1000000000LL);
  return pthread_mutex_timedlock(mutex, &deadline);
}
