// Reading images from files: every failure names the file.
#include "vision/image_io.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>

#include "common/error.h"

namespace verge {
namespace {

namespace fs = std::filesystem;

// Alike dds/test_dds_choice.cpp's fixture on purpose: a folder of its own per test process.
class ImageIo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("verge_image_io_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  void ExpectError(const std::string& path, const std::string& words) {
    try {
      ReadGrayImage(path);
      ADD_FAILURE() << "accepted " << path;
    } catch (const InputError& e) {
      EXPECT_EQ(e.input(), path);
      EXPECT_NE(e.problem().find(words), std::string::npos) << e.what();
    }
  }
  fs::path dir_;
};

TEST_F(ImageIo, MissingEmptyAndNonImageFiles) {
  ExpectError(Path("nope.png"), "no such file");
  std::ofstream(Path("empty.png")).close();
  ExpectError(Path("empty.png"), "empty");
  std::ofstream(Path("text.png")) << "this is not an image\n";
  ExpectError(Path("text.png"), "cannot be decoded");
  ExpectError(dir_.string(), "folder");
}

TEST_F(ImageIo, ColourAndSixteenBitBecomeEightBitGray) {
  cv::Mat colour(30, 40, CV_8UC3, cv::Scalar(10, 200, 30));
  ASSERT_TRUE(cv::imwrite(Path("c.png"), colour));
  const cv::Mat g = ReadGrayImage(Path("c.png"));
  EXPECT_EQ(g.type(), CV_8UC1);
  EXPECT_EQ(g.size(), cv::Size(40, 30));
  cv::Mat deep(30, 40, CV_16UC1, cv::Scalar(65535));
  ASSERT_TRUE(cv::imwrite(Path("d.png"), deep));
  const cv::Mat d = ReadGrayImage(Path("d.png"));
  EXPECT_EQ(d.type(), CV_8UC1);
  EXPECT_EQ(d.at<uint8_t>(0, 0), 255);
}

TEST(FitInsideFrame, ScalesLargeImagesDownKeepingTheAspect) {
  double scale = 0;
  const cv::Mat big(1110, 1282, CV_8U, cv::Scalar(5));
  const cv::Mat fit = FitInsideFrame(big, kPaperFrame, &scale);
  EXPECT_EQ(fit.cols, 512);
  EXPECT_LE(fit.rows, 480);
  EXPECT_NEAR(scale, 512.0 / 1282.0, 1e-9);
  const cv::Mat small(400, 500, CV_8U, cv::Scalar(5));
  EXPECT_EQ(FitInsideFrame(small, kPaperFrame, &scale).size(), small.size());
  EXPECT_EQ(scale, 1.0);
}

}  // namespace
}  // namespace verge
