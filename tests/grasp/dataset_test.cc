// Datasets: the Jacquard and Cornell layouts walked and told apart, with clear errors.
#include "grasp/dataset.h"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "grasp/cornell.h"
#include "grasp/image_io.h"
#include "grasp/jacquard.h"
#include "testutil/error_of.h"
#include "testutil/temp_dir.h"

namespace orangesim::grasp {
namespace {

using orangesim::testing::errorOf;
using orangesim::testing::TempDir;
using ::testing::HasSubstr;

TEST(Dataset, WalksJacquardLayoutAndDetectsFormat) {
  TempDir dir;
  cv::Mat depth(64, 48, CV_32F, cv::Scalar(0.5f));
  for (const std::string obj : {"b2", "a1"}) {
    for (int i = 0; i < 2; ++i) {
      const std::string stem = dir / (obj + "/" + std::to_string(i) + "_" + obj);
      std::filesystem::create_directories(dir.path() / obj);
      writeJacquardGrasps(stem + "_grasps.txt", {{{10, 10}, 0, 20, 5}});
      writeDepthTiff(stem + "_perfect_depth.tiff", depth);
    }
  }
  const Dataset d = Dataset::open(dir.path().string());
  EXPECT_EQ(d.format(), DatasetFormat::kJacquard);
  ASSERT_EQ(d.size(), 4u);
  EXPECT_EQ(d.samples()[0].name, "0_a1");
  EXPECT_EQ(d.samples()[0].object, "a1");
  EXPECT_EQ(d.samples()[3].name, "1_b2");
  EXPECT_EQ(d.find("1_a1"), 1);
  EXPECT_EQ(d.find("nope"), -1);
  EXPECT_EQ(d.imageSize(0), cv::Size(48, 64));
  EXPECT_NEAR(d.depth(2).at<float>(5, 5), 0.5f, 1e-7);
  EXPECT_TRUE(d.samples()[0].rgb.empty());
}

// The sensor's depth instead of the perfect one, where every image has it.
TEST(Dataset, ReadsTheStereoDepthWhenToldAndSaysWhichImageLacksIt) {
  TempDir dir;
  std::filesystem::create_directories(dir.path() / "a");
  for (int i = 0; i < 2; ++i) {
    const std::string stem = dir / ("a/" + std::to_string(i) + "_a");
    writeJacquardGrasps(stem + "_grasps.txt", {{{10, 10}, 0, 20, 5}});
    writeDepthTiff(stem + "_perfect_depth.tiff", cv::Mat(8, 8, CV_32F, cv::Scalar(0.5f)));
    writeDepthTiff(stem + "_stereo_depth.tiff", cv::Mat(8, 8, CV_32F, cv::Scalar(0.51f)));
  }
  Dataset d = Dataset::open(dir.path().string());
  EXPECT_EQ(d.depthSource(), DepthSource::kPerfect);
  EXPECT_NEAR(d.depth(1).at<float>(3, 3), 0.5f, 1e-7);
  d.useDepth(DepthSource::kStereo);
  EXPECT_NEAR(d.depth(1).at<float>(3, 3), 0.51f, 1e-7);
  EXPECT_EQ(parseDepthSource(toString(DepthSource::kStereo)), DepthSource::kStereo);
  EXPECT_THAT(errorOf([] { parseDepthSource("noisy"); }), HasSubstr("perfect or stereo"));
  std::filesystem::remove(dir / "a/1_a_stereo_depth.tiff");
  Dataset without = Dataset::open(dir.path().string());
  EXPECT_THAT(errorOf([&] { without.useDepth(DepthSource::kStereo); }),
              HasSubstr("1_a in " + dir.path().string() + " has no _stereo_depth.tiff"));
  EXPECT_EQ(without.depthSource(), DepthSource::kPerfect);
}

// A camera's focal length, for a model that crops by metres: from each image's scene file, else
// from the set's camera.json, else unknown (0); a file without a positive one is an error.
TEST(Dataset, FocalLengthComesFromTheSceneFileOrTheSetsCameraFile) {
  TempDir dir;
  for (int i = 0; i < 2; ++i) {
    const std::string stem = dir / ("a/" + std::to_string(i) + "_a");
    std::filesystem::create_directories(dir.path() / "a");
    writeJacquardGrasps(stem + "_grasps.txt", {{{10, 10}, 0, 20, 5}});
    writeDepthTiff(stem + "_perfect_depth.tiff", cv::Mat(8, 8, CV_32F, cv::Scalar(0.5f)));
  }
  testing::writeFile(dir / "a/0_a_scene.json", R"({"camera": {"intrinsics": {"fx": 512.5}}})");
  const Dataset d = Dataset::open(dir.path().string());
  EXPECT_DOUBLE_EQ(d.focalLength(0), 512.5);
  EXPECT_DOUBLE_EQ(d.focalLength(1), 0);
  testing::writeFile(dir / "camera.json", R"({"fx": 600})");
  EXPECT_DOUBLE_EQ(d.focalLength(1), 600);
  EXPECT_DOUBLE_EQ(d.focalLength(0), 512.5);  // the image's own camera first
  testing::writeFile(dir / "camera.json", R"({"fx": -1})");
  EXPECT_THAT(errorOf([&] { d.focalLength(1); }), HasSubstr("camera.json: no positive focal"));
  testing::writeFile(dir / "a/0_a_scene.json", "{}");
  EXPECT_THAT(errorOf([&] { d.focalLength(0); }), HasSubstr("camera.intrinsics.fx"));
}

TEST(Dataset, CornellLayoutAndClearErrors) {
  TempDir dir;
  std::filesystem::create_directories(dir.path() / "01");
  writeCornellGrasps(dir / "01/pcd0100cpos.txt", {{{240, 320}, 0, 50, 20}});
  const Dataset d = Dataset::open(dir.path().string());
  EXPECT_EQ(d.format(), DatasetFormat::kCornell);
  EXPECT_EQ(d.samples()[0].name, "pcd0100");
  EXPECT_EQ(d.imageSize(0), cv::Size(640, 480));
  EXPECT_THAT(errorOf([&] { d.depth(0); }), HasSubstr("has no depth image"));
  EXPECT_THAT(errorOf([&] { Dataset::open(dir / "missing"); }), HasSubstr("does not exist"));
  TempDir empty;
  EXPECT_THAT(errorOf([&] { Dataset::open(empty.path().string()); }), HasSubstr("no Jacquard"));
  EXPECT_THAT(errorOf([&] { Dataset::open(dir.path().string(), DatasetFormat::kJacquard); }),
              HasSubstr("no jacquard annotation files"));
}

}  // namespace
}  // namespace orangesim::grasp
