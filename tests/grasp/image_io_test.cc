// Image files: sizes read from headers, depth checks, writing leaves the image as it was.
#include "grasp/image_io.h"

#include <cmath>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "testutil/command.h"
#include "testutil/error_of.h"
#include "testutil/temp_dir.h"

namespace orangesim::grasp {
namespace {

using orangesim::testing::errorOf;
using orangesim::testing::runCommand;
using orangesim::testing::TempDir;
using orangesim::testing::writeFile;
using ::testing::HasSubstr;

TEST(ImageIo, SizesFromHeadersAndDepthChecks) {
  TempDir dir;
  writeDepthTiff(dir / "d.tiff", cv::Mat(30, 70, CV_32F, cv::Scalar(1.0f)));
  writeImage(dir / "m.png", cv::Mat(31, 71, CV_8U, cv::Scalar(255)));
  EXPECT_EQ(readImageSize(dir / "d.tiff"), cv::Size(70, 30));
  EXPECT_EQ(readImageSize(dir / "m.png"), cv::Size(71, 31));
  writeImage(dir / "rgb.png", cv::Mat(10, 10, CV_8UC3, cv::Scalar(1, 2, 3)));
  EXPECT_THAT(errorOf([&] { readDepth(dir / "rgb.png"); }), HasSubstr("3 channels"));
  writeImage(dir / "mm.png", cv::Mat(10, 10, CV_16U, cv::Scalar(1250)));
  EXPECT_NEAR(readDepth(dir / "mm.png").at<float>(3, 3), 1.25f, 1e-6);
  writeFile(dir / "junk.tiff", "not an image");
  EXPECT_THAT(errorOf([&] { readDepth(dir / "junk.tiff"); }), HasSubstr("junk.tiff: cannot read"));
  EXPECT_THAT(errorOf([&] { readImageSize(dir / "absent.png"); }), HasSubstr("cannot open"));
}

// libtiff may encode in the rows it is handed: the writer must not let it rewrite the caller's
// image (a dataset generator goes on using the depth it has just written).
TEST(ImageIo, WritingADepthLeavesTheImageAsItWas) {
  TempDir dir;
  cv::Mat depth(20, 30, CV_32F);
  cv::randu(depth, 0.4, 1.2);
  const cv::Mat before = depth.clone();
  writeDepthTiff(dir / "d.tiff", depth);
  EXPECT_EQ(cv::norm(depth, before, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(readDepth(dir / "d.tiff"), before, cv::NORM_INF), 0.0);
}

// A Jacquard-format set must open in the tools its users have: GG-CNN's loader reads depth with
// imageio/tifffile, others use Pillow or OpenCV. Debian's python3-tifffile has no imagecodecs, so
// a predictor it cannot undo would fail here (it did, with the floating-point predictor).
TEST(ImageIo, DepthTiffsOpenInDebiansPythonReaders) {
  TempDir dir;
  cv::Mat depth(24, 40, CV_32F);
  cv::randu(depth, 0.4, 1.2);
  depth.at<float>(5, 7) = 0.75f;
  writeDepthTiff(dir / "d.tiff", depth);
  const std::string script =
      "import sys, numpy, tifffile, imageio, cv2\n"
      "from PIL import Image\n"
      "f = sys.argv[1]\n"
      "for name, read in [('tifffile', tifffile.imread), ('imageio', imageio.imread),\n"
      "                   ('pillow', lambda p: numpy.array(Image.open(p))),\n"
      "                   ('opencv', lambda p: cv2.imread(p, cv2.IMREAD_UNCHANGED))]:\n"
      "    a = read(f)\n"
      "    print(name, a.dtype, a.shape, '%.4f' % a[5, 7])\n";
  writeFile(dir / "read.py", script);
  const std::string out =
      runCommand("/usr/bin/python3 " + (dir / "read.py") + " " + (dir / "d.tiff") + " 2>&1").out;
  for (const char* reader : {"tifffile", "imageio", "pillow", "opencv"})
    EXPECT_THAT(out, HasSubstr(std::string(reader) + " float32 (24, 40) 0.7500")) << out;
}

}  // namespace
}  // namespace orangesim::grasp
