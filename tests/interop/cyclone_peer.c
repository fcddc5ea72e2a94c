/* A Cyclone DDS peer of the project's Fast DDS processes, in C, with the types
 * that Cyclone's idlc generated from the same idl/ files as fastddsgen.
 *
 *   CYCLONEDDS_URI=file://.../deploy/qos/cyclonedds.xml cyclone_peer DOMAIN TASK MODE
 *
 * 1. Reads the two profiles of TASK that the Fast DDS side publishes on
 *    verge/performance_profile (reliable, transient-local, keep-last 1 per
 *    instance): the overall one (condition "", 5 budgets), written before this
 *    process started (so it arrives through transient-local durability), and
 *    the conditional one (condition "pbin=2,nb=1", 3 budgets), written once the
 *    Fast DDS outcome reader has matched this process's outcome writer. Every
 *    field is compared with the values test_cyclone_interop.cpp wrote
 *    (ExpectedBudget below mirrors its InteropProfile()).
 *    Then, as a task does, writes a CycleRequest (verge/cycle_request, reliable,
 *    transient-local, keep-last 1) once its grant reader has matched, and
 *    reads the CycleGrant (verge/cycle_grant, reliable, volatile, keep-all)
 *    that the Fast DDS side writes in answer; compares it.
 * 2. Writes one TaskOutcome (verge/task_outcome, reliable, volatile, keep-all),
 *    one PerformanceProfile of policy "cyclone" (transient-local) and three
 *    copies of one VergenceTelemetry (verge/vergence_telemetry, best effort,
 *    with an enum), all from the received values, and waits until the
 *    reliable ones are acknowledged.
 *    MODE "frames" instead only reads StereoFrames (verge/stereo_frame, best
 *    effort, keep-last 2: 0.5 MB samples, fragmented over UDP), after telling
 *    the Fast DDS side with a CycleRequest that its reader has matched, until
 *    none came for 1 s; checks each one's pixels and prints how many arrived.
 * 3. MODE "exit": stays 2.5 s (beyond the 1.5 s liveliness lease the Fast DDS
 *    side watches), disposes its profile and leaves cleanly. MODE "hang": waits
 *    to be killed (at most 30 s), so that the other side must notice the death
 *    from the participant lease alone.
 *
 * Exit status: 0 when every step passed, 1 with a message on stderr naming
 * the step or field that failed, 2 for bad arguments. Bounded: every wait has
 * a deadline. */
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dds/dds.h"
#include "PerformanceProfile.h"
#include "Scheduling.h"
#include "StereoFrame.h"
#include "VergenceTelemetry.h"

#define WAIT_S 10          /* discovery and delivery */
#define LINGER_MS 2500     /* MODE exit: alive beyond one liveliness lease */
#define HANG_S 30          /* MODE hang: at most this long */
#define COMPUTED_AT 1700000000.25
#define CONDITIONAL "pbin=2,nb=1"

static int failures = 0;

static void fail(const char* what) {
  fprintf(stderr, "cyclone_peer: %s\n", what);
  ++failures;
}

static void check_double(const char* field, double got, double want) {
  if (got != want) {
    fprintf(stderr, "cyclone_peer: %s = %.17g, expected %.17g\n", field, got, want);
    ++failures;
  }
}

static void check_long(const char* field, long long got, long long want) {
  if (got != want) {
    fprintf(stderr, "cyclone_peer: %s = %lld, expected %lld\n", field, got, want);
    ++failures;
  }
}

static void check_string(const char* field, const char* got, const char* want) {
  if (strcmp(got, want) != 0) {
    fprintf(stderr, "cyclone_peer: %s = \"%s\", expected \"%s\"\n", field, got, want);
    ++failures;
  }
}

static dds_entity_t must(dds_entity_t e, const char* what) {
  if (e < 0) {
    fprintf(stderr, "cyclone_peer: %s: %s\n", what, dds_strretcode(e));
    exit(1);
  }
  return e;
}

/* The budget k (1-based) as the Fast DDS side fills it (InteropProfile()). */
static verge_msg_BudgetStats ExpectedBudget(int k) {
  verge_msg_BudgetStats b;
  memset(&b, 0, sizeof b);
  b.k = (uint16_t)k;
  b.success_rate = 1.0 - 1.0 / (k + 1);
  b.success_ci_low = b.success_rate - 0.05;
  b.success_ci_high = fmin(1.0, b.success_rate + 0.05);
  b.sigma_c = 2.0 / k;
  b.sigma_c_ci_low = 1.5 / k;
  b.sigma_c_ci_high = 2.5 / k;
  b.accuracy_hist_min_bin = -2 - k;
  b.accuracy_bin_cols = 1.0 / (8 * k);
  b.cycle_mean_s = 0.9;
  b.cycle_p50_s = 0.85;
  b.cycle_p90_s = 1.3;
  b.cycle_max_s = 1.74;
  b.dropped_fraction = 0.1;
  b.trials = 100u + (uint32_t)k;
  return b;
}
/* accuracy_hist of budget k: k + 2 columns 1, 2, ..., with the last one 10 * k. */
static uint32_t ExpectedHist(int k, uint32_t i) { return i + 1 == (uint32_t)k + 2 ? 10u * (uint32_t)k : i + 1; }

static void CheckBudget(const char* which, uint32_t i, const verge_msg_BudgetStats* got) {
  const int k = (int)i + 1;
  const verge_msg_BudgetStats want = ExpectedBudget(k);
  char f[160];
#define F(name) (snprintf(f, sizeof f, "%s budgets[%u].%s", which, i, name), f)
  check_long(F("k"), got->k, want.k);
  check_double(F("success_rate"), got->success_rate, want.success_rate);
  check_double(F("success_ci_low"), got->success_ci_low, want.success_ci_low);
  check_double(F("success_ci_high"), got->success_ci_high, want.success_ci_high);
  check_double(F("sigma_c"), got->sigma_c, want.sigma_c);
  check_double(F("sigma_c_ci_low"), got->sigma_c_ci_low, want.sigma_c_ci_low);
  check_double(F("sigma_c_ci_high"), got->sigma_c_ci_high, want.sigma_c_ci_high);
  check_long(F("accuracy_hist_min_bin"), got->accuracy_hist_min_bin, want.accuracy_hist_min_bin);
  check_double(F("accuracy_bin_cols"), got->accuracy_bin_cols, want.accuracy_bin_cols);
  check_double(F("cycle_mean_s"), got->cycle_mean_s, want.cycle_mean_s);
  check_double(F("cycle_p50_s"), got->cycle_p50_s, want.cycle_p50_s);
  check_double(F("cycle_p90_s"), got->cycle_p90_s, want.cycle_p90_s);
  check_double(F("cycle_max_s"), got->cycle_max_s, want.cycle_max_s);
  check_double(F("dropped_fraction"), got->dropped_fraction, want.dropped_fraction);
  check_long(F("trials"), got->trials, want.trials);
  check_long(F("accuracy_hist length"), got->accuracy_hist._length, k + 2);
  for (uint32_t c = 0; c < got->accuracy_hist._length && c < (uint32_t)k + 2; ++c) {
    snprintf(f, sizeof f, "%s budgets[%u].accuracy_hist[%u]", which, i, c);
    check_long(f, got->accuracy_hist._buffer[c], ExpectedHist(k, c));
  }
#undef F
}

static void CheckProfile(const verge_msg_PerformanceProfile* p, const char* task, bool conditional) {
  const char* which = conditional ? "conditional profile" : "overall profile";
  char f[160];
  snprintf(f, sizeof f, "%s task", which);
  check_string(f, p->task, task);
  snprintf(f, sizeof f, "%s policy", which);
  check_string(f, p->policy, "specialised");
  snprintf(f, sizeof f, "%s serving", which);
  check_long(f, p->serving, !conditional);
  snprintf(f, sizeof f, "%s computed_at_unix_s", which);
  check_double(f, p->computed_at_unix_s, COMPUTED_AT + (conditional ? 1.0 : 0.0));
  snprintf(f, sizeof f, "%s column_px", which);
  check_double(f, p->column_px, conditional ? 16.0 : 8.0);
  snprintf(f, sizeof f, "%s budgets length", which);
  check_long(f, p->budgets._length, conditional ? 3 : 5);
  for (uint32_t i = 0; i < p->budgets._length && i < 5; ++i) CheckBudget(which, i, &p->budgets._buffer[i]);
}

struct Received {
  bool overall, conditional, grant;
  struct verge_msg_GrantId grant_id;
  double overall_sigma_c_3;   /* budgets[2].sigma_c of the overall profile */
  double overall_success_5;   /* budgets[4].success_rate */
  uint32_t conditional_trials_1;
};

/* Takes what arrived on the profile reader; checks the profiles of `task`. */
/* Alike TakeGrants on purpose: one dds_take loop a topic, typed by its sample. */
static void TakeProfiles(dds_entity_t reader, const char* task, struct Received* r) {
  void* samples[8] = {NULL};
  dds_sample_info_t infos[8];
  const dds_return_t n = dds_take(reader, samples, infos, 8, 8);
  if (n < 0) must(n, "dds_take(profiles)");
  for (int i = 0; i < n; ++i) {
    const verge_msg_PerformanceProfile* p = samples[i];
    if (!infos[i].valid_data || strcmp(p->task, task) != 0) continue;
    if (strcmp(p->policy, "cyclone") == 0) continue;  /* our own, through our reader */
    const bool conditional = strcmp(p->condition, CONDITIONAL) == 0;
    if (!conditional && p->condition[0] != '\0') {
      check_string("profile condition", p->condition, "\"\" or " CONDITIONAL);
      continue;
    }
    CheckProfile(p, task, conditional);
    if (conditional) {
      r->conditional = true;
      if (p->budgets._length > 0) r->conditional_trials_1 = p->budgets._buffer[0].trials;
    } else {
      r->overall = true;
      if (p->budgets._length >= 5) {
        r->overall_sigma_c_3 = p->budgets._buffer[2].sigma_c;
        r->overall_success_5 = p->budgets._buffer[4].success_rate;
      }
    }
  }
  if (n > 0) dds_return_loan(reader, samples, n);
}

/* The grant the Fast DDS side writes (test_cyclone_interop.cpp: InteropGrant()). */
static void CheckGrant(const verge_msg_CycleGrant* g, const char* task) {
  check_long("grant id.epoch", (long long)g->id.epoch, 0x123456789ABCLL);
  check_long("grant id.seq", (long long)g->id.seq, 7);
  check_long("grant revision", g->revision, 1);
  check_string("grant task", g->task, task);
  check_long("grant cycles", g->cycles, 5);
  check_double("grant start_unix_s", g->start_unix_s, COMPUTED_AT + 10.0);
  check_double("grant period_s", g->period_s, 0.7);
  check_double("grant deadline_unix_s", g->deadline_unix_s, COMPUTED_AT + 13.5);
  check_double("grant issued_at_unix_s", g->issued_at_unix_s, COMPUTED_AT + 9.75);
}

static void TakeGrants(dds_entity_t reader, const char* task, struct Received* r) {
  void* samples[4] = {NULL};
  dds_sample_info_t infos[4];
  const dds_return_t n = dds_take(reader, samples, infos, 4, 4);
  if (n < 0) must(n, "dds_take(grants)");
  for (int i = 0; i < n; ++i) {
    const verge_msg_CycleGrant* g = samples[i];
    if (!infos[i].valid_data || strcmp(g->task, task) != 0) continue;
    if (r->grant) fail("a second grant arrived (one was written)");
    CheckGrant(g, task);
    r->grant = true;
    r->grant_id = g->id;
  }
  if (n > 0) dds_return_loan(reader, samples, n);
}

/* The QoS of deploy/qos/topics.xml for each role. */
enum Role { kProfile, kRequest, kGrant, kOutcome, kTelemetry };

static dds_qos_t* TopicQos(enum Role role, bool writer) {
  dds_qos_t* q = dds_create_qos();
  if (role == kTelemetry) {
    dds_qset_reliability(q, DDS_RELIABILITY_BEST_EFFORT, 0);
    dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
    dds_qset_history(q, DDS_HISTORY_KEEP_LAST, writer ? 16 : 64);
    return q;
  }
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(200));
  if (role == kProfile || role == kRequest) {
    dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
    dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
    const int32_t n = role == kProfile ? 4096 : 1024;
    dds_qset_resource_limits(q, n, n, 1);
  } else {
    dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
    dds_qset_history(q, DDS_HISTORY_KEEP_ALL, DDS_LENGTH_UNLIMITED);
    dds_qset_resource_limits(q, 1024, 1, 1024);
  }
  if (writer) dds_qset_liveliness(q, DDS_LIVELINESS_AUTOMATIC, DDS_MSECS(1500));
  return q;
}

static dds_entity_t Endpoint(dds_entity_t pp, dds_entity_t topic, enum Role role, bool writer) {
  dds_qos_t* q = TopicQos(role, writer);
  const dds_entity_t e = writer ? dds_create_writer(pp, topic, q, NULL) : dds_create_reader(pp, topic, q, NULL);
  dds_delete_qos(q);
  return must(e, writer ? "dds_create_writer" : "dds_create_reader");
}

/* A profile of policy "cyclone" for the Fast DDS reader to validate and compare. */
static void FillOwnProfile(verge_msg_PerformanceProfile* p, verge_msg_BudgetStats* budgets, uint32_t* hist,
                           const char* task, const struct Received* r) {
  memset(p, 0, sizeof *p);
  snprintf(p->task, sizeof p->task, "%s", task);
  snprintf(p->policy, sizeof p->policy, "cyclone");
  p->serving = false;
  p->computed_at_unix_s = COMPUTED_AT + 2.0;
  p->column_px = 12.5;
  for (int i = 0; i < 2; ++i) {
    budgets[i] = ExpectedBudget(i + 1);
    budgets[i].trials = r->conditional_trials_1 + 10u * (uint32_t)i;  /* 101, 111: echoed */
  }
  for (uint32_t c = 0; c < 4; ++c) hist[c] = 7u * c;
  budgets[0].accuracy_hist._length = budgets[0].accuracy_hist._maximum = 4;
  budgets[0].accuracy_hist._buffer = hist;
  p->budgets._length = p->budgets._maximum = 2;
  p->budgets._buffer = budgets;
}

static void FillOutcome(verge_msg_TaskOutcome* o, const char* task, const struct Received* r) {
  memset(o, 0, sizeof *o);
  o->grant_id.epoch = 0xFEDCBA9876ULL;
  o->grant_id.seq = 42;
  o->revision = 3;
  snprintf(o->task, sizeof o->task, "%s", task);
  o->cycles_executed = 4;
  o->cycles_dropped = 1;
  o->cycles_returned = 2;
  o->success = true;
  o->final_p_px = -r->overall_sigma_c_3;  /* -2/3: echoed */
  o->utility = r->overall_success_5;      /* 5/6: echoed */
  o->finished_at_unix_s = COMPUTED_AT + 3.0;
  /* 128 characters: the bound of the failure string. */
  for (int i = 0; i < 128; ++i) o->failure[i] = (char)('A' + i % 26);
  o->failure[128] = '\0';
}

/* Counts the disposals of `task`'s instances that reach the profile reader
 * (informational: a Fast DDS dispose carries only the MD5 key hash of this
 * 195-byte key, which Cyclone cannot turn back into a key). */
static int WatchDisposals(dds_entity_t reader, const char* task) {
  void* samples[8] = {NULL};
  dds_sample_info_t infos[8];
  const dds_return_t n = dds_take(reader, samples, infos, 8, 8);
  int disposed = 0;
  for (int i = 0; i < n; ++i) {
    const verge_msg_PerformanceProfile* p = samples[i];
    if (infos[i].instance_state == DDS_IST_NOT_ALIVE_DISPOSED && strcmp(p->task, task) == 0) ++disposed;
  }
  if (n > 0) dds_return_loan(reader, samples, n);
  return disposed;
}

static void FillRequest(verge_msg_CycleRequest* q, const char* task) {
  memset(q, 0, sizeof *q);
  snprintf(q->task, sizeof q->task, "%s", task);
  q->wanted_cycles = 5;
  q->min_cycles = 1;
  q->max_cycles = 9;
  q->required_success_rate = 0.75;
  q->weight = 2.5;
  q->deadline_unix_s = 0.0;
  q->sent_at_unix_s = COMPUTED_AT + 4.0;
}

static void FillTelemetry(verge_msg_VergenceTelemetry* t, const char* task, const struct Received* r) {
  memset(t, 0, sizeof *t);
  snprintf(t->task, sizeof t->task, "%s", task);
  t->grant_id = r->grant_id;  /* echoed */
  t->cycle_index = 2;
  t->frame_sequence = 0x1122334455667788ULL;
  t->dropped = false;
  t->match_valid = true;
  t->p_col = -3;
  t->p2_col = -2;
  t->p_px = -37.25;
  t->action_deg = 0.5;
  t->vergence_deg = 12.25;
  t->pan_deg = -1.5;
  t->tilt_deg = 2.0;
  t->cycle_duration_s = 0.85;
  t->drive_state = verge_msg_DRIVE_MOVING;
  t->t_unix_s = COMPUTED_AT + 5.0;
}

static bool WaitMatched(dds_entity_t writer, dds_time_t deadline) {
  dds_publication_matched_status_t st;
  while (dds_time() < deadline) {
    if (dds_get_publication_matched_status(writer, &st) == 0 && st.current_count > 0) return true;
    dds_sleepfor(DDS_MSECS(5));
  }
  return false;
}

struct Endpoints {
  dds_entity_t profiles, grants;                             /* readers */
  dds_entity_t own_profiles, outcomes, requests, telemetry;  /* writers */
};

static void Publish(const struct Endpoints* e, const char* task, const struct Received* r,
                    verge_msg_PerformanceProfile* own) {
  static verge_msg_BudgetStats budgets[2];
  static uint32_t hist[4];
  FillOwnProfile(own, budgets, hist, task, r);
  verge_msg_TaskOutcome outcome;
  FillOutcome(&outcome, task, r);
  verge_msg_VergenceTelemetry telemetry;
  FillTelemetry(&telemetry, task, r);
  const dds_time_t deadline = dds_time() + DDS_SECS(WAIT_S);
  if (!WaitMatched(e->outcomes, deadline)) fail("the outcome writer matched no reader");
  if (!WaitMatched(e->telemetry, deadline)) fail("the telemetry writer matched no reader");
  if (dds_write(e->own_profiles, own) != 0) fail("dds_write(profile) failed");
  if (dds_write(e->outcomes, &outcome) != 0) fail("dds_write(outcome) failed");
  for (int i = 0; i < 3; ++i) {  /* best effort: three copies */
    if (dds_write(e->telemetry, &telemetry) != 0) fail("dds_write(telemetry) failed");
    dds_sleepfor(DDS_MSECS(10));
  }
  const dds_entity_t acked[] = {e->outcomes, e->own_profiles, e->requests};
  for (int i = 0; i < 3; ++i) {
    if (dds_wait_for_acks(acked[i], DDS_SECS(5)) != 0) fail("a reliable sample was not acknowledged within 5 s");
  }
}

static dds_entity_t Topic(dds_entity_t pp, const dds_topic_descriptor_t* desc, const char* name) {
  return must(dds_create_topic(pp, desc, name, NULL, NULL), name);
}

static struct Endpoints CreateEndpoints(dds_entity_t pp) {
  const dds_entity_t profile = Topic(pp, &verge_msg_PerformanceProfile_desc, "verge/performance_profile");
  const dds_entity_t request = Topic(pp, &verge_msg_CycleRequest_desc, "verge/cycle_request");
  const dds_entity_t grant = Topic(pp, &verge_msg_CycleGrant_desc, "verge/cycle_grant");
  const dds_entity_t outcome = Topic(pp, &verge_msg_TaskOutcome_desc, "verge/task_outcome");
  const dds_entity_t telemetry = Topic(pp, &verge_msg_VergenceTelemetry_desc, "verge/vergence_telemetry");
  struct Endpoints e;
  e.profiles = Endpoint(pp, profile, kProfile, false);
  e.grants = Endpoint(pp, grant, kGrant, false);
  e.own_profiles = Endpoint(pp, profile, kProfile, true);
  e.outcomes = Endpoint(pp, outcome, kOutcome, true);
  e.requests = Endpoint(pp, request, kRequest, true);
  e.telemetry = Endpoint(pp, telemetry, kTelemetry, true);
  return e;
}

/* MODE exit: alive beyond one liveliness lease, watching for disposals, then
 * disposes its own profile. MODE hang: waits to be killed. */
static void Linger(const struct Endpoints* e, const char* task, const char* mode, verge_msg_PerformanceProfile* own) {
  if (strcmp(mode, "hang") == 0) {
    printf("cyclone_peer: published, waiting to be killed\n");
    fflush(stdout);
    dds_sleepfor(DDS_SECS(HANG_S));
    fail("was not killed");
    return;
  }
  int disposals = 0;
  for (int t = 0; t < LINGER_MS; t += 5) {
    disposals += WatchDisposals(e->profiles, task);
    dds_sleepfor(DDS_MSECS(5));
  }
  printf("cyclone_peer: disposals of %s seen from Fast DDS: %d\n", task, disposals);
  if (dds_dispose(e->own_profiles, own) != 0) fail("dds_dispose(profile) failed");
  dds_sleepfor(DDS_MSECS(200));
}

/* Pixel i of a frame as test_cyclone_interop.cpp fills it (FillFrame). */
static uint8_t LeftPixel(uint64_t seq, uint32_t i) { return (uint8_t)((seq + i) & 0xff); }
static uint8_t RightPixel(uint64_t seq, uint32_t i) { return (uint8_t)((3 * seq + i / 512) & 0xff); }

static bool FrameIntact(const verge_msg_StereoFrame* f) {
  if (f->width != verge_msg_kFrameWidth || f->height != verge_msg_kFrameHeight) return false;
  if (f->left_exposure_unix_s != COMPUTED_AT + (double)f->sequence_number / 30.0) return false;
  if (f->right_exposure_unix_s != f->left_exposure_unix_s + 0.001) return false;
  for (uint32_t i = 0; i < verge_msg_kFramePixels; i += 997) {
    if (f->left[i] != LeftPixel(f->sequence_number, i) || f->right[i] != RightPixel(f->sequence_number, i)) return false;
  }
  return f->left[verge_msg_kFramePixels - 1] == LeftPixel(f->sequence_number, verge_msg_kFramePixels - 1) &&
         f->right[verge_msg_kFramePixels - 1] == RightPixel(f->sequence_number, verge_msg_kFramePixels - 1);
}

static bool ReaderMatched(dds_entity_t reader);

/* MODE frames: once the frame reader has matched a writer, says so with a
 * CycleRequest of `task` (the Fast DDS side writes frames only then: a writer
 * matched on its side only may still be unknown here, and data from an
 * unknown writer is dropped), then counts intact frames until none came for
 * 1 s (or WAIT_S). */
static int ReadFrames(dds_entity_t pp, const char* task) {
  const dds_entity_t topic = Topic(pp, &verge_msg_StereoFrame_desc, "verge/stereo_frame");
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_BEST_EFFORT, 0);
  dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 2);
  const dds_entity_t reader = must(dds_create_reader(pp, topic, q, NULL), "dds_create_reader(frames)");
  dds_delete_qos(q);
  const dds_entity_t ready = Endpoint(pp, Topic(pp, &verge_msg_CycleRequest_desc, "verge/cycle_request"), kRequest, true);
  const dds_time_t match_deadline = dds_time() + DDS_SECS(WAIT_S);
  while (!ReaderMatched(reader) && dds_time() < match_deadline) dds_sleepfor(DDS_MSECS(5));
  verge_msg_CycleRequest request;
  FillRequest(&request, task);
  if (dds_write(ready, &request) != 0) fail("dds_write(request) failed");
  int intact = 0, broken = 0;
  uint64_t first = 0, latest = 0;
  const dds_time_t deadline = dds_time() + DDS_SECS(WAIT_S);
  dds_time_t last = 0;
  while (dds_time() < deadline && (last == 0 || dds_time() - last < DDS_SECS(1))) {
    void* samples[2] = {NULL};
    dds_sample_info_t infos[2];
    const dds_return_t n = dds_take(reader, samples, infos, 2, 2);
    for (int i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      const verge_msg_StereoFrame* f = samples[i];
      if (FrameIntact(f)) ++intact; else ++broken;
      if (first == 0) first = f->sequence_number;
      latest = f->sequence_number;
      last = dds_time();
    }
    if (n > 0) dds_return_loan(reader, samples, n);
    dds_sleepfor(DDS_MSECS(2));
  }
  printf("cyclone_peer: frames intact %d, broken %d (sequence numbers %llu..%llu)\n", intact, broken,
         (unsigned long long)first, (unsigned long long)latest);
  if (intact == 0) fail("no intact frame arrived");
  if (broken > 0) fail("broken frames arrived");
  return intact;
}

static bool ReaderMatched(dds_entity_t reader) {
  dds_subscription_matched_status_t st;
  return dds_get_subscription_matched_status(reader, &st) == 0 && st.current_count > 0;
}

/* As a task does: profiles first; once the grant reader has matched, the
 * request; then the grant the Fast DDS side writes in answer to it. */
static void Receive(const struct Endpoints* e, const char* task, struct Received* r) {
  bool requested = false;
  const dds_time_t deadline = dds_time() + DDS_SECS(WAIT_S);
  while (!(r->overall && r->conditional && r->grant) && dds_time() < deadline) {
    TakeProfiles(e->profiles, task, r);
    TakeGrants(e->grants, task, r);
    if (!requested && r->overall && r->conditional && ReaderMatched(e->grants)) {
      verge_msg_CycleRequest request;
      FillRequest(&request, task);
      if (dds_write(e->requests, &request) != 0) fail("dds_write(request) failed");
      requested = true;
    }
    dds_sleepfor(DDS_MSECS(5));
  }
}

int main(int argc, char** argv) {
  if (argc != 4 || (strcmp(argv[3], "exit") != 0 && strcmp(argv[3], "hang") != 0 && strcmp(argv[3], "frames") != 0)) {
    fprintf(stderr, "usage: cyclone_peer DOMAIN TASK exit|hang|frames\n");
    return 2;
  }
  char* end = NULL;
  const long domain = strtol(argv[1], &end, 10);
  if (*argv[1] == '\0' || *end != '\0' || domain < 0 || domain > 232) {
    fprintf(stderr, "cyclone_peer: DOMAIN '%s' is not a domain id 0..232\n", argv[1]);
    return 2;
  }
  const char* task = argv[2];
  const dds_entity_t pp = must(dds_create_participant((dds_domainid_t)domain, NULL, NULL), "dds_create_participant");
  if (strcmp(argv[3], "frames") == 0) {
    ReadFrames(pp, task);
    dds_delete(pp);
    return failures == 0 ? 0 : 1;
  }
  const struct Endpoints e = CreateEndpoints(pp);

  struct Received r = {0};
  Receive(&e, task, &r);
  if (!r.overall) fail("the overall profile never arrived (transient-local from Fast DDS)");
  if (!r.conditional) fail("the conditional profile never arrived");
  if (!r.grant) fail("the grant never arrived");
  if (failures == 0) {
    verge_msg_PerformanceProfile own;
    Publish(&e, task, &r, &own);
    Linger(&e, task, argv[3], &own);
  }
  dds_delete(pp);
  if (failures == 0) printf("cyclone_peer: all checks passed\n");
  return failures == 0 ? 0 : 1;
}
