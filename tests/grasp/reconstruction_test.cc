#include "grasp/reconstruction.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "grasp/cornell.h"
#include "grasp/synthetic_dataset.h"
#include "testutil/temp_dir.h"

namespace orangesim::grasp {
namespace {

using orangesim::testing::TempDir;

SynthOptions sampleOptions(int images) {
  SynthOptions o;
  o.images = images;
  o.seed = 42;
  o.image_size = 512;
  return o;
}

// The experiment the paper's Table I reports: ORANGE's maps reconstruct the annotations at least
// as well as GG-CNN's, clearly so at the strict IoU of 0.50.
TEST(Reconstruction, OrangeMapsAtLeastAsGoodAsGgcnnAtIou050) {
  TempDir dir;
  writeSyntheticDataset(dir.path().string(), sampleOptions(60), false);
  const Dataset d = Dataset::open(dir.path().string());
  ReconstructionOptions o;
  o.progress = false;
  o.threads = 2;
  const ReconstructionResult r = reconstructDataset(d, o);
  EXPECT_EQ(r.images, 60u);
  EXPECT_GT(r.orange.fraction(0), 0.9);
  EXPECT_GE(r.orange.fraction(2), r.ggcnn.fraction(2));
  // Results do not depend on the number of threads.
  o.threads = 1;
  const ReconstructionResult serial = reconstructDataset(d, o);
  EXPECT_EQ(serial.orange.hits, r.orange.hits);
  EXPECT_EQ(serial.ggcnn.hits, r.ggcnn.hits);
}

// A Cornell-layout folder: point clouds with holes, rectangles with a NaN one, the 300 px crop.
TEST(Reconstruction, CornellFolderEndToEnd) {
  TempDir dir;
  cv::Mat depth(kCornellRows, kCornellCols, CV_32F, cv::Scalar(0.7f));
  depth(cv::Rect(280, 220, 80, 40)) = 0.65f;
  depth.at<float>(10, 10) = 0;  // a hole to inpaint
  for (int i = 0; i < 3; ++i) {
    const std::string stem = dir / ("pcd010" + std::to_string(i));
    writeCornellPointCloud(stem + ".txt", depth);
    std::vector<GraspRect> rects;
    for (int k = -2; k <= 2; ++k)
      rects.push_back({{240.0, 320.0 + 8 * k}, kPi / 2 - 0.05 * i, 60, 20});
    writeCornellGrasps(stem + "cpos.txt", rects);
  }
  testing::writeFile(dir / "pcd0100cpos.txt",
                     "300 240\n300 200\n320 200\n320 240\nNaN 1\n2 3\n4 5\n6 7\n");
  const Dataset d = Dataset::open(dir.path().string());
  ASSERT_EQ(d.format(), DatasetFormat::kCornell);
  ReconstructionOptions o;
  o.progress = false;
  o.pictures = 1;
  o.picture_dir = (dir.path() / "pictures").string();
  const ReconstructionResult r = reconstructDataset(d, o);
  EXPECT_EQ(r.images, 3u);
  EXPECT_EQ(r.skipped_nan, 1);
  EXPECT_DOUBLE_EQ(r.orange.fraction(2), 1.0);
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "pictures" / "pcd0100_maps.png"));
}

TEST(Reconstruction, WritesPictures) {
  TempDir dir;
  writeSyntheticDataset((dir.path() / "data").string(), sampleOptions(3), false);
  const Dataset d = Dataset::open((dir.path() / "data").string());
  ReconstructionOptions o;
  o.progress = false;
  o.pictures = 2;
  o.picture_dir = (dir.path() / "pictures").string();
  reconstructDataset(d, o);
  EXPECT_TRUE(
      std::filesystem::exists(dir.path() / "pictures" / (d.samples()[0].name + "_maps.png")));
  EXPECT_TRUE(
      std::filesystem::exists(dir.path() / "pictures" / (d.samples()[1].name + "_maps.png")));
  EXPECT_FALSE(
      std::filesystem::exists(dir.path() / "pictures" / (d.samples()[2].name + "_maps.png")));
}

TEST(Reconstruction, BadAnnotationStopsWithItsFileName) {
  TempDir dir;
  writeSyntheticDataset(dir.path().string(), sampleOptions(2), false);
  const Dataset d = Dataset::open(dir.path().string());
  testing::writeFile(d.samples()[1].grasps, "1;2;3;4;5\nbroken line\n");
  ReconstructionOptions o;
  o.progress = false;
  try {
    reconstructDataset(d, o);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(d.samples()[1].grasps + ":2:"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace orangesim::grasp
