// Dataset generation in the simulator and the simulated grasp test: a tiny dataset is read back
// by the dataset reader, the same seed gives the same files (in one process or two), a stopped
// run resumes, and every annotated grasp it keeps succeeds again when the SGT replays it.
#include "dataset/dataset_generation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "dataset/scene_file.h"
#include "dataset/sgt.h"
#include "grasp/dataset.h"
#include "proposers/recorded.h"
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
