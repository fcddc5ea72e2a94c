/* LD_PRELOAD library for the shutdown tests: like OpenBLAS's library
 * constructor, it starts a thread before main() whose signal mask is empty,
 * so that a process-directed SIGTERM may be delivered to it whatever main()
 * blocks later. The thread is named "verge_early" (visible in
 * /proc/PID/task/TID/comm) so that a test can check it exists and takes
 * signals (SigBlk 0) before it sends one. */
#define _GNU_SOURCE
#include <pthread.h>
#include <signal.h>
#include <unistd.h>

static void* early_thread(void* arg) {
  (void)arg;
  sigset_t none;
  sigemptyset(&none);
  pthread_sigmask(SIG_SETMASK, &none, NULL);
  for (;;) sleep(1);
  return NULL;
}

__attribute__((constructor)) static void start_early_thread(void) {
  pthread_t thread;
  if (pthread_create(&thread, NULL, early_thread, NULL) == 0) {
    pthread_setname_np(thread, "verge_early");
    pthread_detach(thread);
  }
}
