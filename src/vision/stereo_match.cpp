#include "vision/stereo_match.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.h"

namespace verge {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Removes the mean and scales to unit length; false when the RMS (mean
// removed) is below `min_rms`, i.e. the vector is flat and NCC undefined.
bool Normalise(float* __restrict v, int n, double min_rms) {
  float sum = 0;
  for (int i = 0; i < n; ++i) sum += v[i];
  const float mean = sum / n;
  float ss = 0;
  for (int i = 0; i < n; ++i) {
    v[i] -= mean;
    ss += v[i] * v[i];
  }
  const double rms = std::sqrt(double(ss) / n);
  if (!(rms > min_rms) || !(ss > 0)) return false;
  const float inv = static_cast<float>(1.0 / std::sqrt(double(ss)));
  for (int i = 0; i < n; ++i) v[i] *= inv;
  return true;
}

float Dot(const float* __restrict a, const float* __restrict b, int n) {
  float dot = 0;
  for (int i = 0; i < n; ++i) dot += a[i] * b[i];
  return dot;
}

std::string SizeText(const cv::Mat& m) { return std::to_string(m.cols) + "x" + std::to_string(m.rows); }

void CheckImage(const cv::Mat& m, const std::string& name) {
  if (m.empty()) throw InputError(name, "is empty");
  if (m.type() != CV_8UC1) throw InputError(name, "expected an 8-bit single-channel (gray) image");
}

// Columns counted from the peak (FoveaConfig::peak_aligned_columns). Every
// integer offset c in [-R - 1, R + 1], R = K cell + cell / 2 - 1, is scored;
// the peak c* is the best offset in [-R, R]. Window j != 0 holds the offsets
// whose distance from the peak rounds (half away from zero) to j columns,
// c - c* in [j cell - cell / 2, j cell + cell / 2 - 1] for j > 0 and its
// mirror image for j < 0, inside [-R, R]; its score is its best offset's.
// p_col is the fixed column nearest to the peak (lround(c* / cell)), p2_col =
// p_col + j2 with j2 the best window, reliable when |j2| == 1: whatever the
// peak's phase inside its column, p' competes against the peak's own shoulder
// cell / 2 .. 3 cell / 2 - 1 px away.
template <typename ScoreAt>
MatchResult MatchPeakAligned(const FoveaLayout& lay, ScoreAt& score_at, MatchTrace* trace) {
  const FoveaConfig& cfg = lay.config();
  const int cell = cfg.cell_px;
  const int k_max = cfg.search_px / cell;
  const int reach = k_max * cell + cell / 2 - 1;  // R
  const int lo = std::max(-lay.max_offset_px(), -reach - 1), hi = std::min(lay.max_offset_px(), reach + 1);
  std::vector<double> dense(hi - lo + 1);
  for (int c = lo; c <= hi; ++c) dense[c - lo] = score_at(c);
  auto at = [&](int c) { return dense[c - lo]; };

  MatchResult r;
  r.column_px = cell;
  int peak = 0;
  double top = kNaN;
  for (int c = -reach; c <= reach; ++c) {
    const double v = at(c);
    if (!std::isnan(v) && (std::isnan(top) || v > top)) top = v, peak = c;
  }
  // Distance from the peak in columns, rounded half away from zero (mirror-symmetric windows).
  auto window_of = [&](int c) {
    const int d = c - peak;
    return d >= 0 ? (d + cell / 2) / cell : -((-d + cell / 2) / cell);
  };
  const int j_lo = window_of(-reach), j_hi = window_of(reach);
  std::vector<double> windows(j_hi - j_lo + 1, kNaN);
  for (int c = -reach; c <= reach; ++c) {
    const double v = at(c);
    double& w = windows[window_of(c) - j_lo];
    if (!std::isnan(v) && (std::isnan(w) || v > w)) w = v;
  }
  int j2 = 0;
  double s2 = kNaN;
  for (int j = j_lo; j <= j_hi; ++j) {
    const double w = windows[j - j_lo];
    if (j != 0 && !std::isnan(w) && (std::isnan(s2) || w > s2)) s2 = w, j2 = j;
  }
  const int p_col = static_cast<int>(std::lround(double(peak) / cell));
  if (trace) {
    trace->columns.clear();
    trace->scores.clear();
    trace->sample_offsets_px.clear();
    trace->sample_scores.clear();
    trace->fine_offsets_px.clear();
    trace->fine_scores.clear();
    for (int k = -k_max; k <= k_max; ++k) {
      trace->columns.push_back(k);
      const int j = k - p_col;  // the window j columns from the peak, drawn at column k
      trace->scores.push_back(!std::isnan(top) && j >= j_lo && j <= j_hi ? windows[j - j_lo] : kNaN);
    }
    for (int c = lo; c <= hi; ++c) {
      trace->sample_offsets_px.push_back(c);
      trace->sample_scores.push_back(at(c));
    }
    for (int c = std::max(lo, peak - (cell - 1)); c <= std::min(hi, peak + (cell - 1)); ++c) {
      trace->fine_offsets_px.push_back(c);
      trace->fine_scores.push_back(at(c));
    }
  }
  if (std::isnan(top) || std::isnan(s2)) return r;  // fewer than two defined columns: no texture

  r.textured = true;
  r.p_col = p_col;
  r.p2_col = p_col + j2;
  r.score = top;
  r.score2 = s2;
  r.reliable = std::abs(j2) == 1;
  // Refinement: a parabola through the peak and its two neighbours.
  double delta = 0;
  if (peak > lo && peak < hi) {
    const double sm = at(peak - 1), sp = at(peak + 1);
    const double denom = sm - 2 * top + sp;
    if (!std::isnan(sm) && !std::isnan(sp) && denom < 0) delta = std::clamp(0.5 * (sm - sp) / denom, -0.5, 0.5);
  }
  r.p_px = peak + delta;
  return r;
}

}  // namespace

// long: the paper's column match of fixed cells (Figure 5) in the order of
// docs/VISION.md, on buffers shared by the steps.
MatchResult MatchFixed(const FixedFovealImage& left, const FixedFovealImage& right, MatchTrace* trace) {
  const FixedFoveaLayout& lay = left.layout();
  if (&lay != &right.layout() && lay.image_size() != right.layout().image_size())
    throw InputError("right image", "foveated with a different layout than the left image");
  const FoveaConfig& cfg = lay.config();
  const int k_max = lay.max_column();
  const double w = lay.cell_width_px();
  const bool group = cfg.fixed_ties == FixedTies::kGroup;

  // Candidates in column order: one per run (its middle column, the one
  // nearer the centre of an even run) or one per column. Each run is scored
  // once, so the columns of a run score exactly alike.
  struct Candidate {
    int column = 0;
    double score = kNaN;
  };
  std::vector<Candidate> cands;
  std::vector<double> column_score(size_t(2 * k_max + 1), kNaN);
  std::vector<float> a, b;
  for (int k = -k_max; k <= k_max;) {
    const auto [first, last] = lay.Run(k);
    const int n = lay.ColumnDims(k);
    a.resize(size_t(n));
    b.resize(size_t(n));
    left.Column(k, a.data());
    right.Column(-k, b.data());
    double s = kNaN;
    if (Normalise(a.data(), n, cfg.min_feature_rms) && Normalise(b.data(), n, cfg.min_feature_rms))
      s = Dot(a.data(), b.data(), n);
    for (int j = first; j <= last; ++j) column_score[size_t(j + k_max)] = s;
    if (group) {
      const int mid = first >= 0 ? first + (last - first) / 2 : last - (last - first) / 2;
      cands.push_back({mid, s});
    } else {
      for (int j = first; j <= last; ++j) cands.push_back({j, s});
    }
    k = last + 1;
  }
  // Rank: higher score; of equal scores the column nearer the centre, then the negative one.
  auto better = [&](size_t i, size_t j) {
    const Candidate &x = cands[i], &y = cands[j];
    if (x.score != y.score) return x.score > y.score;
    if (std::abs(x.column) != std::abs(y.column)) return std::abs(x.column) < std::abs(y.column);
    return x.column < y.column;
  };
  const size_t none = cands.size();
  size_t best = none, second = none;
  for (size_t i = 0; i < cands.size(); ++i) {
    if (std::isnan(cands[i].score)) continue;
    if (best == none || better(i, best)) {
      second = best;
      best = i;
    } else if (second == none || better(i, second)) {
      second = i;
    }
  }
  if (trace) {
    *trace = MatchTrace{};
    for (int k = -k_max; k <= k_max; ++k) {
      trace->columns.push_back(k);
      trace->scores.push_back(column_score[size_t(k + k_max)]);
      trace->sample_offsets_px.push_back(static_cast<int>(std::lround(k * w)));
      trace->sample_scores.push_back(column_score[size_t(k + k_max)]);
    }
  }
  MatchResult r;
  r.column_px = w;
  if (best == none || second == none) return r;  // fewer than two defined candidates: no texture
  r.textured = true;
  r.p_col = cands[best].column;
  r.p2_col = cands[second].column;
  r.score = cands[best].score;
  r.score2 = cands[second].score;
  r.reliable = (best > second ? best - second : second - best) == 1;
  // Refinement: the vertex of the parabola through the best candidate and
  // its two neighbours at their column centres, within half way to each.
  const double x0 = r.p_col * w;
  r.p_px = x0;
  if (best > 0 && best + 1 < cands.size()) {
    const double xm = cands[best - 1].column * w, xp = cands[best + 1].column * w;
    const double sm = cands[best - 1].score, sp = cands[best + 1].score, s0 = r.score;
    if (!std::isnan(sm) && !std::isnan(sp)) {
      // Newton form: s(x) = sm + d_m (x - xm) + d2 (x - xm)(x - x0).
      const double d_m = (s0 - sm) / (x0 - xm), d_p = (sp - s0) / (xp - x0);
      const double d2 = (d_p - d_m) / (xp - xm);
      if (d2 < 0) {
        const double vertex = 0.5 * (x0 + xm) - d_m / (2 * d2);
        r.p_px = std::clamp(vertex, 0.5 * (xm + x0), 0.5 * (x0 + xp));
      }
    }
  }
  return r;
}

FovealMatcher::FovealMatcher(const FoveaConfig& config) : config_(config) { ValidateFoveaConfig(config_); }

std::shared_ptr<const FoveaLayout> FovealMatcher::Layout(cv::Size image) const {
  std::lock_guard<std::mutex> lock(cache_->mutex);
  if (!cache_->layout || cache_->layout->image_size() != image) cache_->layout = FoveaLayout::Create(config_, image);
  return cache_->layout;
}

std::shared_ptr<const FixedFoveaLayout> FovealMatcher::FixedLayoutFor(cv::Size image) const {
  std::lock_guard<std::mutex> lock(cache_->mutex);
  if (!cache_->fixed || cache_->fixed->image_size() != image) cache_->fixed = FixedFoveaLayout::Create(config_, image);
  return cache_->fixed;
}

cv::Size FovealMatcher::MinImageSize() const {
  return config_.matcher == MatcherKind::kFixed ? FixedFoveaLayout::MinImageSize(config_)
                                                : FoveaLayout::MinImageSize(config_);
}

FixedFovealImage FovealMatcher::FoveateFixed(const cv::Mat& gray) const {
  CheckImage(gray, "image");
  return FixedFovealImage(gray, FixedLayoutFor(gray.size()));
}

FovealImage FovealMatcher::Foveate(const cv::Mat& gray) const {
  CheckImage(gray, "image");
  return FovealImage(gray, Layout(gray.size()));
}

MatchResult FovealMatcher::Match(const cv::Mat& left_gray, const cv::Mat& right_gray, MatchTrace* trace) const {
  CheckImage(left_gray, "left image");
  CheckImage(right_gray, "right image");
  if (left_gray.size() != right_gray.size())
    throw InputError("right image", "is " + SizeText(right_gray) + " but the left image is " + SizeText(left_gray));
  try {
    if (config_.matcher == MatcherKind::kFixed) {
      const auto fixed = FixedLayoutFor(left_gray.size());
      return MatchFixed(FixedFovealImage(left_gray, fixed), FixedFovealImage(right_gray, fixed), trace);
    }
    const auto layout = Layout(left_gray.size());
    return Match(FovealImage(left_gray, layout), FovealImage(right_gray, layout), trace);
  } catch (const InputError& e) {
    if (e.input() != "image") throw;
    throw InputError("left image", e.problem());
  }
}

// long: the dense match in the order of docs/VISION.md (levels, column scores,
// p and p', refinement, trace), on buffers shared by the steps.
MatchResult FovealMatcher::Match(const FovealImage& left, const FovealImage& right, MatchTrace* trace) const {
  const FoveaLayout& lay = left.layout();
  if (&lay != &right.layout() && lay.image_size() != right.layout().image_size())
    throw InputError("right image", "foveated with a different layout than the left image");
  const FoveaConfig& cfg = lay.config();
  const int dims = lay.column_dims();
  const int cell = cfg.cell_px;
  const int k_max = cfg.search_px / cell;
  const double min_rms = cfg.min_feature_rms;
  std::vector<float> a(dims), b(dims);

  // NCC of the symmetric pair at offset c: left block at +c, right block at -c.
  // With image_centred_levels only the levels whose image-centred block holds
  // the pair take part (the vector's tail from ColumnStart(c)).
  auto score_at = [&](int c) {
    left.Column(c, a.data());
    right.Column(-c, b.data());
    const int n0 = lay.ColumnStart(c), n = dims - n0;
    if (!Normalise(a.data() + n0, n, min_rms) || !Normalise(b.data() + n0, n, min_rms)) return kNaN;
    return static_cast<double>(Dot(a.data() + n0, b.data() + n0, n));
  };

  MatchResult r;
  r.column_px = cell;
  if (cfg.peak_aligned_columns) return MatchPeakAligned(lay, score_at, trace);
  // A column's score is the best NCC over its sample offsets, evenly spaced
  // inside the column (k * cell + d, |d| < cell / 2; d = 0 for one sample).
  const int samples = cfg.column_samples;
  std::vector<int> sample_d(samples);
  for (int j = 0; j < samples; ++j)
    sample_d[j] = static_cast<int>(std::floor((j + 0.5) * cell / samples)) - cell / 2;
  std::vector<double> scores(2 * k_max + 1);
  std::vector<int> best_offset(2 * k_max + 1, 0);
  if (trace) {
    trace->sample_offsets_px.clear();
    trace->sample_scores.clear();
  }
  int best = 0, second = 0, defined = 0;
  double s1 = -std::numeric_limits<double>::infinity(), s2 = s1;
  for (int k = -k_max; k <= k_max; ++k) {
    double s = kNaN;
    for (int d : sample_d) {
      const double v = score_at(k * cell + d);
      if (trace) {
        trace->sample_offsets_px.push_back(k * cell + d);
        trace->sample_scores.push_back(v);
      }
      if (!std::isnan(v) && (std::isnan(s) || v > s)) {
        s = v;
        best_offset[k + k_max] = k * cell + d;
      }
    }
    scores[k + k_max] = s;
    if (std::isnan(s)) continue;
    ++defined;
    if (s > s1) {
      second = best;
      s2 = s1;
      best = k;
      s1 = s;
    } else if (s > s2) {
      second = k;
      s2 = s;
    }
  }
  if (trace) {
    trace->columns.clear();
    for (int k = -k_max; k <= k_max; ++k) trace->columns.push_back(k);
    trace->scores = scores;
    trace->fine_offsets_px.clear();
    trace->fine_scores.clear();
  }
  if (defined < 2) return r;  // no texture: stay put, not reliable

  r.textured = true;
  r.p_col = best;
  r.p2_col = second;
  r.score = s1;
  r.score2 = s2;
  r.reliable = std::abs(best - second) == 1;

  // Refinement: integer offsets within cell_px - 1 of the best column's best
  // sample, then a parabola through the best one and its neighbours.
  const int max_off = lay.max_offset_px();
  const int start = best_offset[best + k_max];
  const int lo = std::max(-max_off, start - (cell - 1));
  const int hi = std::min(max_off, start + (cell - 1));
  std::vector<double> fine(hi - lo + 1);
  int arg = start;
  double top = s1;
  for (int c = lo; c <= hi; ++c) {
    const double s = (c == start) ? s1 : score_at(c);
    fine[c - lo] = s;
    if (!std::isnan(s) && s > top) {
      top = s;
      arg = c;
    }
  }
  double delta = 0;
  if (arg > lo && arg < hi) {
    const double sm = fine[arg - 1 - lo], sp = fine[arg + 1 - lo];
    const double denom = sm - 2 * top + sp;
    if (!std::isnan(sm) && !std::isnan(sp) && denom < 0) delta = std::clamp(0.5 * (sm - sp) / denom, -0.5, 0.5);
  }
  r.p_px = arg + delta;
  if (trace) {
    for (int c = lo; c <= hi; ++c) trace->fine_offsets_px.push_back(c);
    trace->fine_scores = fine;
  }
  return r;
}

}  // namespace verge
