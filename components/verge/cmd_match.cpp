// `verge match LEFT RIGHT [--json] [--draw OUT.png] [--matcher fixed|dense]`: the foveal symmetric
// stereo match (paper section 2) on two image files (docs/VISION.md).
#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>

#include <cstdlib>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "cli.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "vision/draw_match.h"
#include "vision/image_io.h"
#include "vision/stereo_match.h"

namespace {

struct MatchArgs {
  std::string left, right, draw;
  bool json = false;
  bool native = false;
  verge::FoveaConfig fovea;
  std::string matcher = "dense", fixed_layout = "frame", fixed_ties = "group";
  std::optional<int> column;  // --column: the fixed pair --draw shows (default p)
};

std::string SizeText(const cv::Mat& m) { return std::to_string(m.cols) + "x" + std::to_string(m.rows); }

void WritePicture(const std::string& path, const cv::Mat& picture) {
  std::vector<uint8_t> buf;
  std::string ext = ".png";
  if (const auto dot = path.rfind('.'); dot != std::string::npos) ext = path.substr(dot);
  bool ok = false;
  try {
    ok = cv::imencode(ext, picture, buf);
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (!ok) throw verge::InputError(path, "cannot encode a picture with the extension '" + ext + "'");
  verge::WriteFileAtomic(path, std::string_view(reinterpret_cast<const char*>(buf.data()), buf.size()));
}

void RunMatch(MatchArgs a) {
  a.fovea.matcher = verge::ParseMatcherKind(a.matcher, "--matcher");
  a.fovea.fixed_layout = verge::ParseFixedLayout(a.fixed_layout, "--fixed-layout");
  a.fovea.fixed_ties = verge::ParseFixedTies(a.fixed_ties, "--fixed-ties");
  cv::Mat left = verge::ReadGrayImage(a.left);
  cv::Mat right = verge::ReadGrayImage(a.right);
  if (left.size() != right.size())
    throw verge::InputError(a.right, "is " + SizeText(right) + " but " + a.left + " is " + SizeText(left) +
                                         "; a stereo pair must have one size");
  double scale = 1.0;
  if (!a.native) {
    left = verge::FitInsideFrame(left, verge::kPaperFrame, &scale);
    right = verge::FitInsideFrame(right, verge::kPaperFrame, nullptr);
  }
  const verge::FovealMatcher matcher(a.fovea);
  auto fit = [&](auto layout_for) {
    try {
      return layout_for(left.size());
    } catch (const verge::InputError& e) {
      throw verge::InputError(a.left, e.problem() + (scale < 1.0 ? " (after scaling to fit 512x480)" : ""));
    }
  };
  verge::MatchTrace trace;
  verge::MatchResult r;
  if (a.fovea.matcher == verge::MatcherKind::kFixed) {
    const auto layout = fit([&](cv::Size s) { return matcher.FixedLayoutFor(s); });
    r = matcher.Match(verge::FixedFovealImage(left, layout), verge::FixedFovealImage(right, layout), &trace);
    const int column = a.column.value_or(r.p_col);
    if (std::abs(column) > layout->max_column())
      throw verge::InputError("--column", "must be within +-" + std::to_string(layout->max_column()) + ", got " +
                                              std::to_string(column));
    if (!a.draw.empty()) WritePicture(a.draw, verge::DrawFixedMatch(left, right, *layout, r, trace, column));
  } else {
    if (a.column) throw verge::InputError("--column", "is for --matcher fixed (the dense picture shows p)");
    const auto layout = fit([&](cv::Size s) { return matcher.Layout(s); });
    r = matcher.Match(verge::FovealImage(left, layout), verge::FovealImage(right, layout), &trace);
    if (!a.draw.empty()) WritePicture(a.draw, verge::DrawMatch(left, right, *layout, r, trace));
  }
  if (a.json) {
    std::cout << fmt::format(
        "{{\"p_px\": {:.3f}, \"p_col\": {}, \"p2_col\": {}, \"column_px\": {}, \"reliable\": {}, \"score\": {:.4f}, "
        "\"score2\": {:.4f}, \"textured\": {}, \"scale\": {:.6g}}}\n",
        r.p_px, r.p_col, r.p2_col, r.column_px, r.reliable ? "true" : "false", r.score, r.score2,
        r.textured ? "true" : "false", scale);
  } else {
    std::cout << fmt::format("p_px     {:+.2f} px from the image centre ({})\n", r.p_px,
                             r.p_px > 0 ? "converge" : r.p_px < 0 ? "diverge" : "stay");
    std::cout << fmt::format("p, p'    {:+d}, {:+d} (columns of {} px)\n", r.p_col, r.p2_col, r.column_px);
    std::cout << fmt::format("scores   {:.4f}, {:.4f} (NCC)\n", r.score, r.score2);
    std::cout << fmt::format("reliable {}{}\n", r.reliable ? "yes (p and p' adjacent)" : "no",
                             r.textured ? "" : " (no texture)");
    if (scale < 1.0)
      std::cout << fmt::format("scale    {:.4f} (images scaled to {}; pixels are of the scaled image)\n", scale,
                               SizeText(left));
  }
}

verge::cli::Registrar reg("match", [](CLI::App& app) {
  auto args = std::make_shared<MatchArgs>();
  auto* cmd = app.add_subcommand(
      "match",
      "Foveal symmetric column-wise stereo match of two image files: the best column p, the second best p', "
      "their NCC scores, the reliability bit (p, p' adjacent) and p refined to pixels (p_px > 0: converge)");
  cmd->add_option("LEFT", args->left, "Left image file (any format OpenCV reads; colour is converted to gray)")
      ->required();
  cmd->add_option("RIGHT", args->right, "Right image file, the same size as LEFT")->required();
  cmd->add_flag("--json", args->json,
                "Print one JSON object: p_px, p_col, p2_col, column_px, reliable, score, score2 (and textured, scale)");
  cmd->add_option("--draw", args->draw, "Write a picture of the match (cells, best and second-best columns) here");
  cmd->add_flag("--native", args->native,
                "Match at the files' own resolution (default: images larger than 512x480 are scaled down to fit)");
  cmd->add_option("--levels", args->fovea.levels, "Resolution levels L")->capture_default_str();
  cmd->add_option("--block", args->fovea.block, "Cells per side of each level's block B")->capture_default_str();
  cmd->add_option("--cell-px", args->fovea.cell_px, "Finest cell side = column width, pixels")->capture_default_str();
  cmd->add_option("--search-px", args->fovea.search_px, "Symmetric search range +-pixels (a multiple of the cell)")
      ->capture_default_str();
  cmd->add_option("--matcher", args->matcher, "fixed (the paper's fixed foveal cells) or dense")->capture_default_str();
  cmd->add_option("--fixed-layout", args->fixed_layout,
                  "fixed matcher: frame (coarsest block = the frame) or cells (finest cell --cell-px)")
      ->capture_default_str();
  cmd->add_option("--fixed-sigma", args->fovea.fixed_sigma_cells, "fixed matcher: filter sigma in cell widths")
      ->capture_default_str();
  cmd->add_option("--fixed-ties", args->fixed_ties, "fixed matcher: group (a run of identical columns is one) or centre")
      ->capture_default_str();
  cmd->add_option("--column", args->column, "fixed matcher: the column pair --draw shows (default p)");
  cmd->callback([args] { RunMatch(*args); });
});

}  // namespace
