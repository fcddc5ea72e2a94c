#include "vision/draw_match.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace verge {

namespace {

const cv::Scalar kBest(60, 200, 60), kSecond(0, 150, 255), kRefined(255, 0, 255);
const cv::Scalar kLevelColour[] = {{255, 255, 0}, {255, 160, 0}, {255, 60, 60}, {200, 0, 140}, {120, 0, 200},
                                   {60, 0, 255}};

cv::Point P(double x, double y, int zoom) {
  return {static_cast<int>(std::lround(x * zoom)), static_cast<int>(std::lround(y * zoom))};
}

// Shades a column pair (x in pixel-edge coordinates) over the coarsest block's height.
void ShadeColumn(cv::Mat& canvas, double x_edge, double width, double top, double bottom, int zoom,
                 const cv::Scalar& colour) {
  cv::Mat overlay = canvas.clone();
  cv::rectangle(overlay, P(x_edge, top, zoom), P(x_edge + width, bottom, zoom), colour, cv::FILLED);
  cv::addWeighted(overlay, 0.35, canvas, 0.65, 0, canvas);
  cv::rectangle(canvas, P(x_edge, top, zoom), P(x_edge + width, bottom, zoom), colour, 2);
}

void DrawView(cv::Mat& view, const FoveaLayout& lay, const MatchResult& r, int sign, int zoom) {
  const FoveaConfig& cfg = lay.config();
  const double cx = lay.centre().x + 0.5, cy = lay.centre().y + 0.5;  // pixel-edge coordinates
  const double half = 0.5 * cfg.block * cfg.cell_px * (1 << (cfg.levels - 1));
  const double cell = cfg.cell_px;
  // The image centre.
  cv::line(view, P(cx - 6, cy, zoom), P(cx + 6, cy, zoom), {255, 255, 255}, 1);
  cv::line(view, P(cx, cy - 6, zoom), P(cx, cy + 6, zoom), {255, 255, 255}, 1);
  if (r.textured) {
    ShadeColumn(view, cx + sign * r.p2_col * cell - cell / 2, cell, cy - half, cy + half, zoom, kSecond);
    ShadeColumn(view, cx + sign * r.p_col * cell - cell / 2, cell, cy - half, cy + half, zoom, kBest);
  }
  // The foveal block of every level, centred where the best column pair matched.
  for (const FovealCell& c : lay.Cells(sign * r.p_col * cell)) {
    const cv::Scalar colour = kLevelColour[c.level % 6];
    cv::rectangle(view, P(c.rect.x, c.rect.y, zoom), P(c.rect.x + c.rect.width, c.rect.y + c.rect.height, zoom),
                  colour, c.in_column ? 2 : 1);
  }
  const double xr = cx + sign * r.p_px;
  cv::line(view, P(xr, cy - half - 10, zoom), P(xr, cy + half + 10, zoom), kRefined, 2);
}

// Both views side by side under a banner, the score curve over the columns underneath.
cv::Mat Compose(const cv::Mat& lv, const cv::Mat& rv, const MatchResult& r, const MatchTrace& trace, int levels,
                const std::string& legend, double column_px) {
  const int gap = 8, banner = 96, chart = 220;
  const int width = lv.cols + gap + rv.cols;
  cv::Mat canvas(banner + lv.rows + chart, width, CV_8UC3, cv::Scalar(30, 30, 30));
  lv.copyTo(canvas(cv::Rect(0, banner, lv.cols, lv.rows)));
  rv.copyTo(canvas(cv::Rect(lv.cols + gap, banner, rv.cols, rv.rows)));

  char line[256];
  std::snprintf(line, sizeof line, "p_px %+.2f   p %+d   p' %+d   score %.3f   score2 %.3f   %s%s", r.p_px, r.p_col,
                r.p2_col, r.score, r.score2, r.reliable ? "RELIABLE (p, p' adjacent)" : "not reliable",
                r.textured ? "" : " (no texture)");
  cv::putText(canvas, line, {12, 30}, cv::FONT_HERSHEY_SIMPLEX, 0.8, {255, 255, 255}, 2, cv::LINE_AA);
  cv::putText(canvas, legend, {12, 58}, cv::FONT_HERSHEY_SIMPLEX, 0.55, {200, 200, 200}, 1, cv::LINE_AA);
  for (int l = 0; l < levels; ++l) {  // level colour legend, third line
    const int x = 12 + 90 * l;
    cv::rectangle(canvas, {x, 70}, {x + 18, 88}, kLevelColour[l % 6], cv::FILLED);
    cv::putText(canvas, "level " + std::to_string(l), {x + 22, 86}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {220, 220, 220}, 1,
                cv::LINE_AA);
  }

  // The score curve: NCC against column index.
  const int top = banner + lv.rows + 20, bottom = top + chart - 50, left_x = 60, right_x = width - 30;
  cv::rectangle(canvas, {left_x, top}, {right_x, bottom}, {90, 90, 90}, 1);
  auto sy = [&](double s) { return static_cast<int>(std::lround(bottom - (s + 1.0) / 2.0 * (bottom - top))); };
  cv::line(canvas, {left_x, sy(0)}, {right_x, sy(0)}, {70, 70, 70}, 1);
  cv::putText(canvas, "+1", {20, top + 10}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {200, 200, 200}, 1, cv::LINE_AA);
  cv::putText(canvas, " 0", {20, sy(0) + 5}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {200, 200, 200}, 1, cv::LINE_AA);
  cv::putText(canvas, "-1", {20, bottom}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {200, 200, 200}, 1, cv::LINE_AA);
  const size_t n = trace.columns.size();
  if (n > 1) {
    auto sx = [&](size_t i) { return left_x + static_cast<int>((right_x - left_x) * (i + 0.5) / n); };
    cv::Point prev(-1, -1);
    for (size_t i = 0; i < n; ++i) {
      const double s = trace.scores[i];
      const int k = trace.columns[i];
      cv::putText(canvas, std::to_string(k), {sx(i) - 8, bottom + 20}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
                  {200, 200, 200}, 1, cv::LINE_AA);
      if (std::isnan(s)) {
        prev = {-1, -1};
        continue;
      }
      const cv::Point pt(sx(i), sy(s));
      if (prev.x >= 0) cv::line(canvas, prev, pt, {220, 220, 220}, 2, cv::LINE_AA);
      const cv::Scalar c = (r.textured && k == r.p_col) ? kBest : (r.textured && k == r.p2_col) ? kSecond
                                                                                             : cv::Scalar(220, 220, 220);
      cv::circle(canvas, pt, 5, c, cv::FILLED, cv::LINE_AA);
      prev = pt;
    }
    char unit[32];
    std::snprintf(unit, sizeof unit, "%g", column_px);
    cv::putText(canvas, std::string("NCC per column (column index, one column = ") + unit + " px)",
                {left_x, bottom + 42}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {200, 200, 200}, 1, cv::LINE_AA);
  }
  return canvas;
}

cv::Mat GrayView(const cv::Mat& gray, int zoom) {
  cv::Mat big, bgr;
  cv::resize(gray, big, {}, zoom, zoom, cv::INTER_NEAREST);
  cv::cvtColor(big, bgr, cv::COLOR_GRAY2BGR);
  return bgr;
}

// The fixed representation on one view: every cell thin; the cells of
// column k filled in their level's colour and outlined thick, those of row 0
// numbered in vector order; the column strip outlined in green.
void DrawFixedView(cv::Mat& view, const FixedFoveaLayout& lay, int k, int zoom) {
  const double w = lay.cell_width_px();
  const double cx = lay.centre().x + 0.5, cy = lay.centre().y + 0.5;  // pixel-edge coordinates
  const std::vector<int>& used = lay.ColumnCells(k);
  cv::Mat overlay = view.clone();
  for (int c : used) {
    const cv::Rect2d& q = lay.cell(c).rect;
    cv::rectangle(overlay, P(q.x, q.y, zoom), P(q.x + q.width, q.y + q.height, zoom),
                  kLevelColour[lay.cell(c).level % 6], cv::FILLED);
  }
  cv::addWeighted(overlay, 0.3, view, 0.7, 0, view);
  for (int c = 0; c < lay.num_cells(); ++c) {
    const FixedCell& cell = lay.cell(c);
    const bool in = std::find(used.begin(), used.end(), c) != used.end();
    cv::rectangle(view, P(cell.rect.x, cell.rect.y, zoom), P(cell.rect.br().x, cell.rect.br().y, zoom),
                  kLevelColour[cell.level % 6], in ? 2 : 1);
  }
  int order = 0;
  for (int c : used) {
    const FixedCell& cell = lay.cell(c);
    if (cell.row != 0) continue;
    const cv::Rect2d& q = cell.rect;
    cv::putText(view, std::to_string(++order), P(q.x + 2, q.y + q.height * (0.25 + 0.18 * cell.level), zoom),
                cv::FONT_HERSHEY_SIMPLEX, 0.45 * zoom, kLevelColour[cell.level % 6], 1 + zoom / 2, cv::LINE_AA);
  }
  const double half_h = 0.5 * lay.config().block * lay.cell_height_px() * (1 << (lay.config().levels - 1));
  cv::rectangle(view, P(cx + k * w - w / 2, cy - half_h, zoom), P(cx + k * w + w / 2, cy + half_h, zoom), kBest, 2);
  cv::line(view, P(cx - 6, cy, zoom), P(cx + 6, cy, zoom), {255, 255, 255}, 1);
  cv::line(view, P(cx, cy - 6, zoom), P(cx, cy + 6, zoom), {255, 255, 255}, 1);
}

}  // namespace

cv::Mat DrawMatch(const cv::Mat& left, const cv::Mat& right, const FoveaLayout& lay, const MatchResult& r,
                  const MatchTrace& trace, int zoom) {
  zoom = std::max(1, zoom);
  cv::Mat lv = GrayView(left, zoom), rv = GrayView(right, zoom);
  DrawView(lv, lay, r, +1, zoom);
  DrawView(rv, lay, r, -1, zoom);
  char legend[256];
  std::snprintf(legend, sizeof legend,
                "left (block at +c) | right (block at -c)   green: best column pair   orange: second best   "
                "magenta: refined p_px   cells: %d levels x %dx%d",
                lay.config().levels, lay.config().block, lay.config().block);
  return Compose(lv, rv, r, trace, lay.config().levels, legend, lay.config().cell_px);
}

cv::Mat DrawFixedMatch(const cv::Mat& left, const cv::Mat& right, const FixedFoveaLayout& lay, const MatchResult& r,
                       const MatchTrace& trace, int column, int zoom) {
  zoom = std::max(1, zoom);
  cv::Mat lv = GrayView(left, zoom), rv = GrayView(right, zoom);
  DrawFixedView(lv, lay, column, zoom);
  DrawFixedView(rv, lay, -column, zoom);
  char legend[256];
  std::snprintf(legend, sizeof legend,
                "column pair %+d: left column %+d | right column %+d (green)   filled: its %d cells x 6 features, "
                "row 0 numbered in vector order",
                column, column, -column, static_cast<int>(lay.ColumnCells(column).size()));
  return Compose(lv, rv, r, trace, lay.config().levels, legend, lay.cell_width_px());
}

}  // namespace verge
