// `verge match LEFT RIGHT [--json] [--draw OUT.png]`: the foveal symmetric
// stereo match (paper section 2) on two image files (docs/VISION.md).
#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>

#include <iostream>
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
};

std::string SizeText(const cv::Mat& m) { return std::to_string(m.cols) + "x" + std::to_string(m.rows); }

void RunMatch(const MatchArgs& a) {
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
  std::shared_ptr<const verge::FoveaLayout> layout;
  try {
    layout = matcher.Layout(left.size());
  } catch (const verge::InputError& e) {
    throw verge::InputError(a.left, e.problem() + (scale < 1.0 ? " (after scaling to fit 512x480)" : ""));
  }
  verge::MatchTrace trace;
  const verge::MatchResult r = matcher.Match(verge::FovealImage(left, layout), verge::FovealImage(right, layout), &trace);

  if (!a.draw.empty()) {
    const cv::Mat picture = verge::DrawMatch(left, right, *layout, r, trace);
    std::vector<uint8_t> buf;
    std::string ext = ".png";
    if (const auto dot = a.draw.rfind('.'); dot != std::string::npos) ext = a.draw.substr(dot);
    bool ok = false;
    try {
      ok = cv::imencode(ext, picture, buf);
    } catch (const cv::Exception&) {
      ok = false;
    }
    if (!ok) throw verge::InputError(a.draw, "cannot encode a picture with the extension '" + ext + "'");
    verge::WriteFileAtomic(a.draw, std::string_view(reinterpret_cast<const char*>(buf.data()), buf.size()));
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
  cmd->callback([args] { RunMatch(*args); });
});

}  // namespace
