// Every incoming type: a good sample passes, each kind of bad sample is
// rejected with a reason that names the field.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "dds/validate.h"
#include "dds_test_util.h"

namespace verge::dds {
namespace {

using testing::MakeGrant;
using testing::MakeOutcome;
using testing::MakeProfile;
using testing::MakeRequest;
using testing::MakeTelemetry;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

template <class T>
struct BadCase {
  const char* what;
  std::function<void(T&)> spoil;
  const char* field;  // the reason must start with this
};

template <class T>
void ExpectRejected(const T& good, const std::vector<BadCase<T>>& cases, const ValidationContext& context = {}) {
  ASSERT_EQ(Validate(good, context), "") << "the good sample must pass";
  for (const auto& c : cases) {
    T bad = good;
    c.spoil(bad);
    const std::string reason = Validate(bad, context);
    EXPECT_EQ(reason.rfind(c.field, 0), 0u) << c.what << ": got '" << reason << "', expected field " << c.field;
  }
}

TEST(DdsValidate, PerformanceProfile) {
  using P = msg::PerformanceProfile;
  ExpectRejected<P>(MakeProfile("vergence", "specialised", "pbin=2,nb=1", 10), {
      {"empty task", [](P& p) { p.task(""); }, "task"},
      {"control byte in policy", [](P& p) { p.policy("spe\x01"); }, "policy"},
      {"NaN computed_at", [](P& p) { p.computed_at_unix_s(kNaN); }, "computed_at_unix_s"},
      {"future computed_at", [](P& p) { p.computed_at_unix_s(UnixTimeNow() + 3600); }, "computed_at_unix_s"},
      {"zero column width", [](P& p) { p.column_px(0.0); }, "column_px"},
      {"NaN column width", [](P& p) { p.column_px(kNaN); }, "column_px"},
      {"no budgets", [](P& p) { p.budgets().clear(); }, "budgets"},
      {"too many budgets", [](P& p) { p.budgets().resize(65); }, "budgets"},
      {"k out of order", [](P& p) { p.budgets()[3].k(7); }, "budgets[3].k"},
      {"NaN success rate", [](P& p) { p.budgets()[2].success_rate(kNaN); }, "budgets[2].success_rate"},
      {"success rate above 1", [](P& p) { p.budgets()[0].success_rate(1.5); }, "budgets[0].success_rate"},
      {"rate outside its interval", [](P& p) { p.budgets()[1].success_ci_high(0.1); }, "budgets[1].success_rate"},
      {"negative sigma_c", [](P& p) { p.budgets()[4].sigma_c(-1.0); }, "budgets[4].sigma_c"},
      {"inf sigma_c", [](P& p) { p.budgets()[4].sigma_c(kInf); }, "budgets[4].sigma_c"},
      {"oversized histogram", [](P& p) { p.budgets()[0].accuracy_hist(std::vector<uint32_t>(257, 0)); },
       "budgets[0].accuracy_hist"},
      {"zero bin width", [](P& p) { p.budgets()[1].accuracy_bin_cols(0.0); }, "budgets[1].accuracy_bin_cols"},
      {"bin wider than a column", [](P& p) { p.budgets()[1].accuracy_bin_cols(2.0); }, "budgets[1].accuracy_bin_cols"},
      {"NaN bin width", [](P& p) { p.budgets()[1].accuracy_bin_cols(kNaN); }, "budgets[1].accuracy_bin_cols"},
      {"histogram starting far out", [](P& p) { p.budgets()[1].accuracy_hist_min_bin(-2000); },
       "budgets[1].accuracy_hist_min_bin"},
      {"histogram beyond trials", [](P& p) { p.budgets()[0].trials(3); }, "budgets[0].accuracy_hist"},
      {"NaN cycle mean", [](P& p) { p.budgets()[5].cycle_mean_s(kNaN); }, "budgets[5].cycle_mean_s"},
      {"cycle stats out of order", [](P& p) { p.budgets()[5].cycle_p90_s(0.1); }, "budgets[5].cycle_p50_s"},
      {"dropped fraction above 1", [](P& p) { p.budgets()[9].dropped_fraction(2.0); }, "budgets[9].dropped_fraction"},
  });
  // More budgets than this reader's K.
  ValidationContext small_k;
  small_k.max_k = 5;
  EXPECT_EQ(Validate(MakeProfile("vergence", "specialised", "", 10), small_k).rfind("budgets", 0), 0u);
  // Unknown task.
  std::set<std::string> known = {"vergence"};
  ValidationContext known_context;
  known_context.known_tasks = &known;
  EXPECT_EQ(Validate(MakeProfile("vergence", "specialised", "", 3), known_context), "");
  EXPECT_EQ(Validate(MakeProfile("intruder", "specialised", "", 3), known_context), "task: unknown task 'intruder'");
}

TEST(DdsValidate, CycleRequest) {
  using R = msg::CycleRequest;
  ExpectRejected<R>(MakeRequest("vergence"), {
      {"empty task", [](R& r) { r.task(""); }, "task"},
      {"huge max", [](R& r) { r.max_cycles(60000); }, "max_cycles"},
      {"min above max", [](R& r) { r.min_cycles(9); }, "min_cycles"},
      {"wanted above max", [](R& r) { r.wanted_cycles(9); }, "wanted_cycles"},
      {"NaN rate", [](R& r) { r.required_success_rate(kNaN); }, "required_success_rate"},
      {"rate above 1", [](R& r) { r.required_success_rate(1.01); }, "required_success_rate"},
      {"zero weight", [](R& r) { r.weight(0.0); }, "weight"},
      {"inf weight", [](R& r) { r.weight(kInf); }, "weight"},
      {"NaN deadline", [](R& r) { r.deadline_unix_s(kNaN); }, "deadline_unix_s"},
      {"negative deadline", [](R& r) { r.deadline_unix_s(-5.0); }, "deadline_unix_s"},
      {"sent in the future", [](R& r) { r.sent_at_unix_s(UnixTimeNow() + 100); }, "sent_at_unix_s"},
  });
}

TEST(DdsValidate, CycleGrant) {
  using G = msg::CycleGrant;
  ExpectRejected<G>(MakeGrant("vergence", 1), {
      {"empty task", [](G& g) { g.task(""); }, "task"},
      {"huge cycles", [](G& g) { g.cycles(5000); }, "cycles"},
      {"first revision revokes", [](G& g) { g.cycles(0); }, "cycles"},
      {"zero period", [](G& g) { g.period_s(0.0); }, "period_s"},
      {"NaN period", [](G& g) { g.period_s(kNaN); }, "period_s"},
      {"inf start", [](G& g) { g.start_unix_s(kInf); }, "start_unix_s"},
      {"start not a Unix time", [](G& g) { g.start_unix_s(12.0); }, "start_unix_s"},
      {"start more than one period in the past",
       [](G& g) { g.start_unix_s(UnixTimeNow() - 2.0); g.deadline_unix_s(UnixTimeNow() + 5.0); }, "start_unix_s"},
      {"deadline before start", [](G& g) { g.deadline_unix_s(g.start_unix_s() - 1.0); }, "deadline_unix_s"},
      {"NaN issued_at", [](G& g) { g.issued_at_unix_s(kNaN); }, "issued_at_unix_s"},
  });
  // A later revision of a grant under way starts in the past: that is fine.
  auto revised = MakeGrant("vergence", 1, /*revision=*/2, /*cycles=*/1);
  revised.start_unix_s(UnixTimeNow() - 5.0);
  EXPECT_EQ(Validate(revised, {}), "");
  // Unknown task.
  std::set<std::string> known = {"vergence"};
  ValidationContext context;
  context.known_tasks = &known;
  EXPECT_EQ(Validate(MakeGrant("other", 1), context), "task: unknown task 'other'");
}

TEST(DdsValidate, TaskOutcome) {
  using O = msg::TaskOutcome;
  ExpectRejected<O>(MakeOutcome("vergence", 4), {
      {"empty task", [](O& o) { o.task(""); }, "task"},
      {"too many cycles", [](O& o) { o.cycles_dropped(60000); }, "cycles_executed + cycles_dropped"},
      {"NaN final p", [](O& o) { o.final_p_px(kNaN); }, "final_p_px"},
      {"huge final p", [](O& o) { o.final_p_px(1e9); }, "final_p_px"},
      {"inf utility", [](O& o) { o.utility(-kInf); }, "utility"},
      {"NaN finished_at", [](O& o) { o.finished_at_unix_s(kNaN); }, "finished_at_unix_s"},
      {"unprintable failure", [](O& o) { o.failure("bus\x7f off"); }, "failure"},
  });
  ValidationContext context;
  context.is_known_grant = [](const msg::GrantId& id) { return id.seq() == 4; };
  EXPECT_EQ(Validate(MakeOutcome("vergence", 4), context), "");
  EXPECT_EQ(Validate(MakeOutcome("vergence", 5), context), "grant_id: unknown grant 1000:5");
}

TEST(DdsValidate, StereoFrame) {
  // 0.5 MB: keep the frames off the stack.
  auto good = std::make_unique<msg::StereoFrame>();
  good->width(msg::kFrameWidth);
  good->height(msg::kFrameHeight);
  good->left_exposure_unix_s(UnixTimeNow());
  good->right_exposure_unix_s(UnixTimeNow());
  EXPECT_EQ(Validate(*good, {}), "");
  auto bad = std::make_unique<msg::StereoFrame>(*good);
  bad->width(640);
  EXPECT_EQ(Validate(*bad, {}).rfind("width x height", 0), 0u);
  *bad = *good;
  bad->left_exposure_unix_s(kNaN);
  EXPECT_EQ(Validate(*bad, {}), "left_exposure_unix_s: NaN");
  *bad = *good;
  bad->right_exposure_unix_s(good->left_exposure_unix_s() - 3.0);
  EXPECT_EQ(Validate(*bad, {}).rfind("right_exposure_unix_s", 0), 0u);
}

TEST(DdsValidate, VergenceTelemetry) {
  using T = msg::VergenceTelemetry;
  ExpectRejected<T>(MakeTelemetry("vergence"), {
      {"empty task", [](T& t) { t.task(""); }, "task"},
      {"unknown drive state", [](T& t) { t.drive_state(static_cast<msg::DriveState>(77)); }, "drive_state"},
      {"huge p_col", [](T& t) { t.p_col(1 << 30); }, "p_col"},
      {"NaN p_px", [](T& t) { t.p_px(kNaN); }, "p_px"},
      {"inf action", [](T& t) { t.action_deg(kInf); }, "action_deg"},
      {"negative duration", [](T& t) { t.cycle_duration_s(-0.1); }, "cycle_duration_s"},
      {"NaN time", [](T& t) { t.t_unix_s(kNaN); }, "t_unix_s"},
  });
}

TEST(DdsValidate, NamesAreBoundedAndPrintable) {
  EXPECT_EQ(CheckName("task", "vergence", false), "");
  EXPECT_EQ(CheckName("condition", "", true), "");
  EXPECT_EQ(CheckName("task", "", false), "task: empty");
  EXPECT_EQ(CheckName("task", std::string(65, 'a'), false), "task: 65 characters, more than 64");
  EXPECT_EQ(CheckName("task", "a b", false), "task: character 1 (byte 0x20) is not allowed in a name");
}

}  // namespace
}  // namespace verge::dds
