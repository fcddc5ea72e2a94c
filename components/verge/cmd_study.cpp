// `verge study reliability`: the reliability study, factorial over matchers x
// scene classes. Open loop: each pair is one trial's world (BeginTrial of a
// scenario reduced to one class) seen at a starting vergence error drawn
// uniformly so that the true per-image offset covers +-max-offset px; the
// pair is matched by every matcher. Per |true offset| bin it reports
//
//   rel       fraction reliable (p and p' adjacent, paper section 3)
//   rel+4px   fraction reliable and |p_px - s| <= 4 px (reliable and right)
//   P(c|rel)  P(|p_col| <= 1 | reliable)      the paper's 5.1 quantities, here
//   P(c|~rel) P(|p_col| <= 1 | not reliable)  on open-loop pairs
//
// each with its 95 % Wilson interval, and the slope of the fraction reliable
// against |offset| (least squares of the bit on |s|, per 10 px, with its 95 %
// interval). The paper's 0.782 / 0.095 are measured on the system's own |p|
// after closed-loop vergence: `verge evaluate` reports those
// (success_predictor.csv); this study asks how the bit depends on the
// vergence error, which the paper's argument for the bit (section 4: "the
// correlations ... vary smoothly with location") implies but does not
// measure.
//
//   verge study reliability [--scenario FILE] [--classes a,b,mix] [--matchers dense,fixed]
//                           [--pairs N] [--max-offset PX] [--seed S] [--out DIR]
//
// Writes DIR/reliability.csv (one row per matcher, class and bin) and
// DIR/reliability.md (the tables), prints the tables.
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <sstream>
#include <thread>

#include "cli.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "profiles/statistics.h"
#include "progress.h"
#include "rig/scenario.h"
#include "rig/sim_rig.h"
#include "rig/trainer.h"
#include "sim/scene.h"
#include "vision/stereo_match.h"

namespace verge::cli {

std::string DefaultScenarioPath();

namespace {

struct StudyArgs {
  std::string scenario;
  std::vector<std::string> classes;
  std::vector<std::string> matchers{"dense", "fixed"};
  int64_t pairs = 3000;  // per class
  double max_offset_px = 64;
  uint64_t seed = 5;
  int threads = 2;
  std::string out = "out/study";
};

// The bins of |true offset| (px): the search range in steps, then beyond it.
const std::vector<double> kEdges = {0, 8, 16, 32, 48, 64, 80, 120, 200, 400};

struct Counts {
  int64_t n = 0, rel = 0, rel_ok = 0, centred_rel = 0, centred_not = 0;
};

// One matched pair, as the study keeps it.
struct Sample {
  double abs_offset_px = 0;
  bool reliable = false, ok = false, centred = false;
};

struct Cell {
  std::string matcher, scene_class;
  std::vector<Counts> bins = std::vector<Counts>(kEdges.size() - 1);
  std::vector<Sample> samples;
};

size_t BinOf(double abs_offset) {
  size_t b = 0;
  while (b + 2 < kEdges.size() && abs_offset >= kEdges[b + 1]) ++b;
  return b;
}

// Least-squares slope of the reliable bit on |offset| (per 10 px) and its 95 %
// interval (normal approximation, residual variance).
struct Slope {
  double per_10px = 0, low = 0, high = 0;
  bool defined = false;
};
Slope ReliabilitySlope(const std::vector<Sample>& s) {
  Slope out;
  const double n = static_cast<double>(s.size());
  if (s.size() < 3) return out;
  double mx = 0, my = 0;
  for (const auto& x : s) mx += x.abs_offset_px, my += x.reliable;
  mx /= n, my /= n;
  double sxx = 0, sxy = 0;
  for (const auto& x : s) sxx += (x.abs_offset_px - mx) * (x.abs_offset_px - mx), sxy += (x.abs_offset_px - mx) * (x.reliable - my);
  if (sxx <= 0) return out;
  const double b = sxy / sxx, a = my - b * mx;
  double rss = 0;
  for (const auto& x : s) {
    const double r = x.reliable - (a + b * x.abs_offset_px);
    rss += r * r;
  }
  const double se = std::sqrt(rss / (n - 2) / sxx);
  out.per_10px = 10 * b;
  out.low = 10 * (b - 1.96 * se);
  out.high = 10 * (b + 1.96 * se);
  out.defined = true;
  return out;
}

std::string Fraction(int64_t k, int64_t n) {
  if (n == 0) return "-";
  const Interval ci = WilsonInterval(k, n);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f [%.2f, %.2f]", double(k) / double(n), ci.low, ci.high);
  return buf;
}

// kMix: the scenario's whole mix as one cell.
constexpr size_t kMix = static_cast<size_t>(-1);

// The scenario reduced to class `c` (kMix: all of them, by share), its
// starting errors spanning +-max_offset px.
Scenario OneClass(const Scenario& all, size_t c, const StereoHead& head, double max_offset_px) {
  Scenario s = all;
  if (c != kMix) {
    s.classes = {all.classes[c]};
    s.classes[0].share = 1.0;
  }
  s.start_vergence = StartVergence::kError;
  const double e = std::abs(head.VergenceErrorForOffsetPx(max_offset_px));
  s.start_error_min_deg = -e;
  s.start_error_max_deg = e;
  return s;
}

// The scenario's classes that --classes names (kMix: the whole mix); all by default.
std::vector<size_t> SelectClasses(const StudyArgs& a, const Scenario& scenario, const std::string& path) {
  std::vector<size_t> classes;
  if (a.classes.empty()) {
    for (size_t c = 0; c < scenario.classes.size(); ++c) classes.push_back(c);
    return classes;
  }
  for (const auto& name : a.classes) {
    if (name == "mix") {
      classes.push_back(kMix);
      continue;
    }
    size_t c = 0;
    while (c < scenario.classes.size() && scenario.classes[c].label != name) ++c;
    if (c == scenario.classes.size()) throw InputError("--classes", "scenario " + path + " has no class '" + name + "'");
    classes.push_back(c);
  }
  return classes;
}

// a.pairs open-loop pairs of one class, matched by every matcher, on
// a.threads workers (each its own rig, sharing the class' scenes). The
// samples of matcher m go to cells[m]; `done` counts pairs across classes.
void SampleClass(const StudyArgs& a, const Scenario& one, size_t class_index, std::vector<FovealMatcher>& matchers,
                 Cell* cells, Progress& progress, std::atomic<int64_t>& done, int64_t total) {
  auto pool = std::make_shared<ScenePool>(one);
  std::atomic<int64_t> next{0};
  std::mutex mutex;
  std::exception_ptr error;
  auto worker = [&] {
    try {
      RigConfig rc;
      rc.vergence_axis = DefaultRigAxis();
      rc.seed = a.seed;
      SimRig rig(one, rc, pool);
      std::vector<std::vector<Sample>> mine(matchers.size());
      for (int64_t i; (i = next++) < a.pairs;) {
        rig.BeginTrial(TrialSeed(a.seed * 1009 + (class_index == kMix ? 997 : class_index), i));
        const double now = rig.loop().Now();
        const auto pair = rig.camera().WaitForPairExposedAfter(now, now + 1.0);
        const auto truth = rig.last_truth();
        if (pair && truth) {
          const double s = truth->offset_px;
          for (size_t m = 0; m < matchers.size(); ++m) {
            const MatchResult r = matchers[m].Match(pair->left, pair->right);
            mine[m].push_back(Sample{std::abs(s), r.reliable, r.reliable && std::abs(r.p_px - s) <= 4.0,
                                     std::abs(r.p_col) <= 1});
          }
        }
        const int64_t d = ++done;
        std::lock_guard lock(mutex);
        progress.Update(d, total);
      }
      std::lock_guard lock(mutex);
      for (size_t m = 0; m < matchers.size(); ++m) {
        auto& dst = cells[m].samples;
        dst.insert(dst.end(), mine[m].begin(), mine[m].end());
      }
    } catch (...) {
      std::lock_guard lock(mutex);
      if (!error) error = std::current_exception();
      next = a.pairs;
    }
  };
  std::vector<std::thread> threads;
  for (int t = 0; t < a.threads; ++t) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  if (error) std::rethrow_exception(error);
}

// One cell's table (Markdown) and rows (CSV): fractions by |s| bin.
void WriteCell(Cell& cell, std::ostringstream& md, std::ostringstream& csv) {
  // Sorted so that the result does not depend on which thread ran which pair.
  std::sort(cell.samples.begin(), cell.samples.end(), [](const Sample& x, const Sample& y) {
    return std::tie(x.abs_offset_px, x.reliable, x.ok, x.centred) < std::tie(y.abs_offset_px, y.reliable, y.ok, y.centred);
  });
  Counts all;
  for (const auto& s : cell.samples) {
    for (Counts* c : {&cell.bins[BinOf(s.abs_offset_px)], &all}) {
      ++c->n;
      c->rel += s.reliable;
      c->rel_ok += s.ok;
      c->centred_rel += s.reliable && s.centred;
      c->centred_not += !s.reliable && s.centred;
    }
  }
  const Slope slope = ReliabilitySlope(cell.samples);
  md << "### matcher " << cell.matcher << ", class " << cell.scene_class << "\n\n";
  md << "| \\|s\\| (px) | n | reliable | reliable, within 4 px | P(\\|p\\|<=1 \\| rel) | P(\\|p\\|<=1 \\| not rel) |\n"
     << "|---|---|---|---|---|---|\n";
  auto row = [&](const std::string& label, const Counts& c) {
    md << "| " << label << " | " << c.n << " | " << Fraction(c.rel, c.n) << " | " << Fraction(c.rel_ok, c.n) << " | "
       << Fraction(c.centred_rel, c.rel) << " | " << Fraction(c.centred_not, c.n - c.rel) << " |\n";
  };
  for (size_t b = 0; b < cell.bins.size(); ++b) {
    const Counts& c = cell.bins[b];
    if (c.n == 0) continue;
    char label[32];
    std::snprintf(label, sizeof label, "%.0f-%.0f", kEdges[b], kEdges[b + 1]);
    row(label, c);
    csv << cell.matcher << ',' << cell.scene_class << ',' << kEdges[b] << ',' << kEdges[b + 1] << ',' << c.n << ','
        << (c.n ? double(c.rel) / c.n : 0) << ',' << (c.n ? double(c.rel_ok) / c.n : 0) << ','
        << (c.rel ? double(c.centred_rel) / c.rel : 0) << ',' << c.rel << ','
        << (c.n - c.rel ? double(c.centred_not) / (c.n - c.rel) : 0) << ',' << c.n - c.rel << '\n';
  }
  row("all", all);
  char buf[160];
  if (slope.defined)
    std::snprintf(buf, sizeof buf, "\nSlope of the fraction reliable against |s|: %+.4f per 10 px [%+.4f, %+.4f].\n\n",
                  slope.per_10px, slope.low, slope.high);
  else
    std::snprintf(buf, sizeof buf, "\nSlope: undefined (too few pairs).\n\n");
  md << buf;
}

void RunStudy(const StudyArgs& a) {
  if (a.pairs < 10 || a.pairs > 10'000'000) throw InputError("--pairs", "must be in 10..10000000");
  if (!(a.max_offset_px > 0 && a.max_offset_px <= 400)) throw InputError("--max-offset", "must be in (0, 400] px");
  if (a.threads < 1 || a.threads > 64) throw InputError("--threads", "must be in 1..64");
  const std::string path = a.scenario.empty() ? DefaultScenarioPath() : a.scenario;
  const Scenario scenario = LoadScenario(path, DefaultTextureDir());
  const std::vector<size_t> classes = SelectClasses(a, scenario, path);
  std::vector<FovealMatcher> matchers;
  for (const auto& m : a.matchers) {
    FoveaConfig fc;
    fc.matcher = ParseMatcherKind(m, "--matchers");
    matchers.emplace_back(fc);
  }
  const StereoHead head(scenario.classes.front().spec.head);

  std::vector<Cell> cells;  // [class][matcher]
  for (size_t c : classes)
    for (const auto& m : a.matchers) cells.push_back(Cell{m, c == kMix ? "mix of " + scenario.name : scenario.classes[c].label});
  Progress progress("study", "pairs");
  const int64_t total = a.pairs * static_cast<int64_t>(classes.size());
  std::atomic<int64_t> done{0};
  for (size_t ci = 0; ci < classes.size(); ++ci) {
    const Scenario one = OneClass(scenario, classes[ci], head, a.max_offset_px);
    SampleClass(a, one, classes[ci], matchers, &cells[ci * matchers.size()], progress, done, total);
  }

  std::ostringstream md, csv;
  csv << "matcher,class,bin_lo_px,bin_hi_px,n,reliable,reliable_within_4px,centred_given_reliable,n_reliable,"
         "centred_given_not,n_not\n";
  md << "Reliability study: scenario " << scenario.name << ", " << a.pairs << " pairs per class, true offsets up to +-"
     << a.max_offset_px << " px, seed " << a.seed << ". Fractions with 95 % Wilson intervals; paper (5.1, closed loop): "
     << "P(|p|<=1 | rel) 0.782, P(|p|<=1 | not rel) 0.095.\n\n";
  for (auto& cell : cells) WriteCell(cell, md, csv);
  std::filesystem::create_directories(a.out);
  WriteFileAtomic(a.out + "/reliability.csv", csv.str());
  WriteFileAtomic(a.out + "/reliability.md", md.str());
  std::cout << md.str() << "written: " << a.out << "/reliability.md, " << a.out << "/reliability.csv ("
            << progress.elapsed_s() << " s)\n";
}

Registrar reg("study", [](CLI::App& app) {
  auto* study = app.add_subcommand("study", "Measurement studies on the simulated head");
  study->require_subcommand(1);
  auto a = std::make_shared<StudyArgs>();
  auto* cmd = study->add_subcommand("reliability", "The reliability bit against the true offset: matchers x scene classes");
  cmd->add_option("--scenario", a->scenario, "scenario YAML whose classes are studied (default deploy/scenarios/default.yaml)");
  cmd->add_option("--classes", a->classes, "class labels of the scenario to study, or mix (the scenario's whole mix); default: every class")->delimiter(',');
  cmd->add_option("--matchers", a->matchers, "matchers: dense, fixed")->delimiter(',')->capture_default_str();
  cmd->add_option("--pairs", a->pairs, "pairs per class")->capture_default_str();
  cmd->add_option("--max-offset", a->max_offset_px, "true offsets span +-this (px)")->capture_default_str();
  cmd->add_option("--seed", a->seed, "seed of the worlds")->capture_default_str();
  cmd->add_option("--threads", a->threads, "worker threads")->capture_default_str();
  cmd->add_option("--out", a->out, "output folder: reliability.csv, reliability.md")->capture_default_str();
  cmd->callback([a] { RunStudy(*a); });
});

}  // namespace
}  // namespace verge::cli
