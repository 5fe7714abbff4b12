// Dataset generation in the simulator and the simulated grasp test: a tiny dataset is read back
// by the dataset reader, the same seed gives the same files (in one process or two), a stopped
// run resumes, and every annotated grasp it keeps succeeds again when the SGT replays it.
#include "dataset/dataset_generation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "dataset/scene_file.h"
#include "dataset/sgt.h"
#include "grasp/dataset.h"
#include "grasp/image_io.h"
#include "proposers/recorded.h"
#include "render/camera.h"
#include "testutil/error_of.h"
#include "testutil/temp_dir.h"

namespace orangesim::dataset {
namespace {

const std::string kRoot = ORANGESIM_SOURCE_DIR;

DatasetOptions tiny(const std::string& out) {
  DatasetOptions o;
  o.out = out;
  o.images = 3;
  o.views = 1;
  o.families = {ObjectFamily::kBox, ObjectFamily::kCylinder, ObjectFamily::kSphere};
  o.image_size = 128;
  o.candidates.centers = 4;
  o.candidates.angles = 2;
  o.jaws = {2, 4};
  o.progress = false;
  return o;
}

TEST(DatasetGeneration, TinyDatasetReadsBackAndTheOracleReplaysIt) {
  testing::TempDir dir;
  const DatasetSummary s = generateDataset(tiny(dir / "d"), kRoot);
  EXPECT_EQ(s.images, 3);
  EXPECT_GT(s.trials, 0);
  ASSERT_GT(s.lines, 0);
  const grasp::Dataset d = grasp::Dataset::open(dir / "d");
  ASSERT_EQ(d.size(), 3u);
  for (std::size_t i = 0; i < d.size(); ++i) {
    const grasp::Sample& sample = d.samples()[i];
    EXPECT_FALSE(sample.stereo_depth.empty());
    EXPECT_FALSE(sample.rgb.empty());
    EXPECT_FALSE(sample.mask.empty());
    EXPECT_EQ(d.imageSize(i), cv::Size(128, 128));
    const cv::Mat depth = d.depth(i);
    double lo = 0, hi = 0;
    cv::minMaxLoc(depth, &lo, &hi);
    EXPECT_GT(lo, 0.3);  // the plane fills the view, between 0.5 and 1 m away
    EXPECT_LT(hi, 1.2);
  }
  // Every image with annotations: its first grasp, executed again from the scene file.
  SgtOptions o;
  for (std::size_t i = 0; i < d.size(); ++i)
    if (!d.grasps(i).empty()) o.indices.push_back(int(i));
  o.progress = false;
  const SgtSummary sgt = runSgt(d, kRoot, o, proposers::AnnotationProposer(d));
  EXPECT_GE(sgt.rate(), 0.9);
  EXPECT_EQ(sgt.records.size(), o.indices.size());
}

// nlohmann's parse of a scene file without its timing.
nlohmann::json sceneWithoutTimes(const std::string& path) {
  nlohmann::json j = nlohmann::json::parse(testing::readFile(path));
  j.erase("statistics");
  return j;
}

TEST(DatasetGeneration, TheSameSeedGivesTheSameFilesInOneProcessOrTwo) {
  testing::TempDir dir;
  DatasetOptions one = tiny(dir / "one"), two = tiny(dir / "two");
  two.jobs = 2;
  // Two processes first: workers are forked only before this process renders (ctest runs each
  // test in a process of its own).
  generateDataset(two, kRoot);
  generateDataset(one, kRoot);
  const grasp::Dataset a = grasp::Dataset::open(dir / "one"), b = grasp::Dataset::open(dir / "two");
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const grasp::Sample &x = a.samples()[i], &y = b.samples()[i];
    EXPECT_EQ(x.name, y.name);
    for (auto file : {&grasp::Sample::grasps, &grasp::Sample::depth, &grasp::Sample::stereo_depth,
                      &grasp::Sample::rgb, &grasp::Sample::mask})
      EXPECT_EQ(testing::readFile(x.*file), testing::readFile(y.*file)) << x.*file;
    EXPECT_EQ(sceneWithoutTimes(sceneFileOf(x.grasps)), sceneWithoutTimes(sceneFileOf(y.grasps)));
  }
}

// A set begun at its second object (--first-object 1) holds the images that the longer set holds
// there, under the same names: two such runs side by side in one tree share no name.
TEST(DatasetGeneration, ASetBegunAtAnObjectHoldsWhatALongerSetHoldsThere) {
  testing::TempDir dir;
  DatasetOptions whole = tiny(dir / "whole"), rest = tiny(dir / "rest");
  whole.images = 2;
  rest.images = 1;
  rest.first_object = 1;
  generateDataset(whole, kRoot);
  generateDataset(rest, kRoot);
  const grasp::Dataset a = grasp::Dataset::open(dir / "whole"),
                       b = grasp::Dataset::open(dir / "rest");
  ASSERT_EQ(b.size(), 1u);
  const int i = a.find(b.samples()[0].name);
  ASSERT_EQ(i, 1) << b.samples()[0].name;
  const grasp::Sample &x = a.samples()[std::size_t(i)], &y = b.samples()[0];
  EXPECT_EQ(x.object, "00001_cylinder");
  for (auto file : {&grasp::Sample::grasps, &grasp::Sample::depth, &grasp::Sample::stereo_depth,
                    &grasp::Sample::rgb, &grasp::Sample::mask})
    EXPECT_EQ(testing::readFile(x.*file), testing::readFile(y.*file)) << x.*file;
  const nlohmann::json g = nlohmann::json::parse(testing::readFile(dir / "rest/generation.json"));
  EXPECT_EQ(g.at("first_object"), 1);
}

TEST(DatasetGeneration, AStoppedRunResumesAndIsNotOverwritten) {
  testing::TempDir dir;
  DatasetOptions o = tiny(dir / "d");
  o.images = 2;
  generateDataset(o, kRoot);
  o.images = 3;
  EXPECT_THAT(testing::errorOf([&] { generateDataset(o, kRoot); }),
              ::testing::HasSubstr("holds 2 images of this dataset already; pass --resume"));
  o.resume = true;
  o.seed = 2;
  EXPECT_THAT(testing::errorOf([&] { generateDataset(o, kRoot); }),
              ::testing::HasSubstr("this dataset was made with seed = 1, not 2"));
  o.seed = 1;
  o.candidates.antipodal_deg = 40;  // the pre-check changes what an image holds
  EXPECT_THAT(testing::errorOf([&] { generateDataset(o, kRoot); }),
              ::testing::HasSubstr("antipodal_deg"));
  o.candidates.antipodal_deg = 0;
  const DatasetSummary s = generateDataset(o, kRoot);
  EXPECT_EQ(s.resumed, 2);
  EXPECT_EQ(s.images, 3);
  EXPECT_EQ(grasp::Dataset::open(dir / "d").size(), 3u);
}

// The YCB test set: the objects' own files copied in, each object its own family (so the SGT
// table is per object).
TEST(DatasetGeneration, YcbObjectsAreCopiedAndEachIsItsOwnFamily) {
  testing::TempDir dir;
  DatasetOptions o = tiny(dir / "y");
  o.ycb = true;
  o.images = 1;
  EXPECT_EQ(generateDataset(o, kRoot).images, 1);
  const SceneFile scene = readSceneFile(dir / "y/001_chips_can/0_001_chips_can_scene.json");
  EXPECT_EQ(scene.object, "001_chips_can");
  EXPECT_EQ(scene.family, "001_chips_can");
  EXPECT_EQ(testing::readFile(dir / "y/001_chips_can/001_chips_can.urdf"),
            testing::readFile(kRoot + "/objects/001_chips_can/001_chips_can.urdf"));
}

// The robot's view: objects standing as made (a pure turn about the vertical) and the camera
// tilted within the range asked for, both recorded for --resume.
TEST(DatasetGeneration, UprightObjectsStandAndTheTiltStaysInItsRange) {
  testing::TempDir dir;
  DatasetOptions o = tiny(dir / "u");
  o.images = 2;
  o.families = {ObjectFamily::kBottle, ObjectFamily::kMug};
  o.upright = 1;
  o.min_tilt_deg = 35;
  o.max_tilt_deg = 45;
  o.min_distance = 0.55;
  o.max_distance = 0.6;
  o.candidates.centers = 1;
  o.jaws = {2};
  generateDataset(o, kRoot);
  for (const char* stem : {"u/00000_bottle/0_00000_bottle", "u/00001_mug/0_00001_mug"}) {
    const SceneFile sf = readSceneFile(dir / (std::string(stem) + "_scene.json"));
    // Standing: the object's z axis is the world's.
    EXPECT_GT(sf.scene.object_pose.rotation().col(2).z(), 0.999) << stem;
    const Eigen::Vector3d axis = sf.camera_pose.rotation().col(2);  // optical axis, world
    const double tilt = std::acos(-axis.z()) * 180 / 3.14159265358979;
    EXPECT_GE(tilt, 35 - 0.5) << stem;
    EXPECT_LE(tilt, 45 + 0.5) << stem;
    const Eigen::Vector3d camera = sf.camera_pose.translation();
    const double distance = (camera - sf.scene.object_pose.translation()).norm();
    EXPECT_GT(distance, 0.5) << stem;  // to the bounds' centre 0.55-0.6 m, the base near it
    EXPECT_LT(distance, 0.75) << stem;
  }
  const nlohmann::json g = nlohmann::json::parse(testing::readFile(dir / "u/generation.json"));
  EXPECT_EQ(g.at("upright"), 1.0);
  EXPECT_EQ(g.at("min_tilt_deg"), 35.0);
  o.upright = 0.5;
  o.resume = true;
  EXPECT_THAT(testing::errorOf([&] { generateDataset(o, kRoot); }),
              ::testing::HasSubstr("upright"));
}

// With --table each drop stands on a finite table: the scene file keeps it, the object rests on
// it with room for the carry, its near edge faces away from the carry, and every pixel of the
// perfect depth is the object, the table's top or the floor below it.
TEST(DatasetGeneration, OnATableTheCameraSeesTheTopTheFloorAndTheObject) {
  testing::TempDir dir;
  DatasetOptions o = tiny(dir / "t");
  o.images = 2;
  o.families = {ObjectFamily::kBox, ObjectFamily::kMug};
  o.table = 1;
  o.min_tilt_deg = 40;
  o.max_tilt_deg = 50;
  o.candidates.centers = 1;
  o.jaws = {2};
  generateDataset(o, kRoot);
  int floor_pixels = 0, top_pixels = 0;
  for (const char* stem : {"t/00000_box/0_00000_box", "t/00001_mug/0_00001_mug"}) {
    const SceneFile sf = readSceneFile(dir / (std::string(stem) + "_scene.json"));
    ASSERT_TRUE(sf.scene.table) << stem;
    const TableTop& t = *sf.scene.table;
    const Eigen::Rotation2Dd yaw(t.yaw);
    const Eigen::Vector2d normal = yaw * Eigen::Vector2d::UnitX();
    EXPECT_LE(normal.x(), 1e-12) << stem;  // the carry (+x) never heads for the near edge
    const Eigen::Vector2d local =
        yaw.inverse() * (sf.scene.object_pose.translation().head<2>() - t.center);
    const double to_near_edge = t.size.x() / 2 - local.x();
    EXPECT_GT(to_near_edge, 0.02) << stem;
    EXPECT_LT(to_near_edge, 0.35) << stem;
    EXPECT_GT(t.size.x() / 2 + local.x(), 0.13) << stem;  // room for the 10 cm carry
    EXPECT_GT(t.size.y() / 2 - std::abs(local.y()), 0.13) << stem;
    const cv::Mat depth = grasp::readDepth(dir / (std::string(stem) + "_perfect_depth.tiff"));
    const cv::Mat mask = cv::imread(dir / (std::string(stem) + "_mask.png"), cv::IMREAD_UNCHANGED);
    const render::Camera camera(sf.intrinsics, sf.camera_pose);
    for (int r = 0; r < depth.rows; ++r)
      for (int c = 0; c < depth.cols; ++c) {
        const float d = depth.at<float>(r, c);
        if (!(d > 0) || mask.at<std::uint8_t>(r, c)) continue;
        const Eigen::Vector3d p = camera.deproject(c + 0.5, r + 0.5, d);
        const Eigen::Vector2d q = yaw.inverse() * (p.head<2>() - t.center);
        const bool on_top =
            std::abs(p.z()) < 5e-3 && (q.array().abs() <= t.size.array() / 2 + 2e-3).all();
        const bool on_floor = std::abs(p.z() + t.height) < 5e-3;
        const bool on_side = p.z() < 0 && p.z() > -0.05 - 2e-3;  // the top's 5 cm edge
        EXPECT_TRUE(on_top || on_floor || on_side)
            << stem << " pixel " << r << ", " << c << " at " << p.transpose();
        floor_pixels += on_floor;
        top_pixels += on_top;
        if (!(on_top || on_floor || on_side)) return;
      }
  }
  EXPECT_GT(top_pixels, 0);
  EXPECT_GT(floor_pixels, 0);  // the floor is in sight past an edge
  const nlohmann::json g = nlohmann::json::parse(testing::readFile(dir / "t/generation.json"));
  EXPECT_EQ(g.at("table"), 1.0);
  o.table = 0.5;
  o.resume = true;
  EXPECT_THAT(testing::errorOf([&] { generateDataset(o, kRoot); }), ::testing::HasSubstr("table"));
}

// With --log-candidates each image also lists its candidates: the contact angle and the outcome
// of every executed one, as many lines as candidates that reached a trial.
TEST(DatasetGeneration, CandidatesAreLoggedWhenAsked) {
  testing::TempDir dir;
  DatasetOptions o = tiny(dir / "d");
  o.images = 1;
  o.log_candidates = true;
  const DatasetSummary s = generateDataset(o, kRoot);
  const grasp::Dataset d = grasp::Dataset::open(dir / "d");
  const std::string stem = d.samples()[0].grasps.substr(0, d.samples()[0].grasps.size() - 11);
  std::ifstream in(stem + "_candidates.jsonl");
  int lines = 0, successes = 0;
  for (std::string line; std::getline(in, line); ++lines) {
    const nlohmann::json j = nlohmann::json::parse(line);
    EXPECT_GE(j.at("contact_angle_deg").get<double>(), 0);
    successes += j.at("success").get<bool>();
  }
  EXPECT_GT(lines, 0);
  EXPECT_LE(lines, s.candidates);
  EXPECT_EQ(successes, s.successes);
}

TEST(DatasetGeneration, BadOptionsAreNamed) {
  DatasetOptions o = tiny("/tmp/unused");
  o.images = 0;
  EXPECT_THAT(testing::errorOf([&] { generateDataset(o, kRoot); }),
              ::testing::HasSubstr("--images must be at least 1"));
  o.images = 1;
  o.first_object = -1;
  EXPECT_THAT(testing::errorOf([&] { generateDataset(o, kRoot); }),
              ::testing::HasSubstr("--first-object"));
  o.first_object = 0;
  o.table = 1.5;
  EXPECT_THAT(testing::errorOf([&] { generateDataset(o, kRoot); }),
              ::testing::HasSubstr("--table must be a share"));
  o.table = 0;
  o.max_tilt_deg = 75;
  EXPECT_THAT(testing::errorOf([&] { generateDataset(o, kRoot); }),
              ::testing::HasSubstr("--max-tilt"));
  o.max_tilt_deg = 30;
  o.min_tilt_deg = 40;
  EXPECT_THAT(testing::errorOf([&] { generateDataset(o, kRoot); }),
              ::testing::HasSubstr("--min-tilt"));
  o.min_tilt_deg = 0;
  o.upright = 1.5;
  EXPECT_THAT(testing::errorOf([&] { generateDataset(o, kRoot); }),
              ::testing::HasSubstr("--upright"));
  o.upright = 0;
  o.max_tilt_deg = 0;
  o.jaws = {5};
  EXPECT_THAT(testing::errorOf([&] { generateScene(o, kRoot, 0); }),
              ::testing::HasSubstr("Jacquard's: 1, 2, 3, 4, 6"));
}

}  // namespace
}  // namespace orangesim::dataset
