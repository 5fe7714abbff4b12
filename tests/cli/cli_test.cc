// The orangesim program end to end: exit codes, one-line errors, and the commands' outputs.
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "testutil/command.h"
#include "testutil/temp_dir.h"

namespace {

using orangesim::testing::TempDir;
using ::testing::HasSubstr;
using ::testing::Not;

using orangesim::testing::CommandResult;

// `env` is put before the command ("NAME=value ..."), for the environment a test needs.
CommandResult run(const std::string& args, const std::string& env = "") {
  const std::string cmd = env + " " + std::string(ORANGESIM_BINARY) + " " + args + " 2>&1";
  return orangesim::testing::runCommand(cmd);  // stdout and stderr together
}

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Cli, HelpListsSubcommands) {
  const CommandResult r = run("--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_THAT(r.out, HasSubstr("maps"));
  EXPECT_THAT(r.out, HasSubstr("eval"));
  EXPECT_THAT(r.out, HasSubstr("dataset"));
  EXPECT_EQ(run("maps --help").status, 0);
  EXPECT_THAT(run("maps --help").out, HasSubstr("--bins"));
}

TEST(Cli, UnknownOptionIsOneLineError) {
  const CommandResult r = run("maps --dataset . --frobnicate");
  EXPECT_NE(r.status, 0);
  EXPECT_EQ(lines(r.out), 1) << r.out;
  EXPECT_THAT(r.out, HasSubstr("--frobnicate"));
}

TEST(Cli, MissingDatasetIsOneLineError) {
  const CommandResult r = run("maps --dataset /nonexistent/data");
  EXPECT_NE(r.status, 0);
  EXPECT_EQ(lines(r.out), 1) << r.out;
  EXPECT_THAT(r.out, HasSubstr("/nonexistent/data"));
  const CommandResult e = run("eval --dataset . --predictions /nonexistent/p.txt");
  EXPECT_NE(e.status, 0);
  EXPECT_EQ(lines(e.out), 1) << e.out;
  EXPECT_THAT(e.out, HasSubstr("/nonexistent/p.txt"));
}

TEST(Cli, NoSubcommandIsAnError) {
  const CommandResult r = run("");
  EXPECT_NE(r.status, 0);
  EXPECT_EQ(lines(r.out), 1) << r.out;
}

// With every flag that claims the reference code's behaviour, `maps` gives the figures the
// unmodified reference code gives on the same set (../shared/peer-check/run_peer.py on
// `dataset synth --images 200 --seed 7 --size 1024`, S 320, N 3, 2026-12-22: ORANGE
// 100 / 100 / 100, GG-CNN 96 / 90 / 1; docs/RESULTS.md, "Interop with the reference code").
TEST(Cli, CompatFlagsGiveTheReferenceCodesFigures) {
  TempDir dir;
  const std::string data = dir / "data";
  ASSERT_EQ(run("dataset synth --out " + data + " --images 200 --seed 7 --size 1024 --no-progress")
                .status,
            0);
  const CommandResult r = run("maps --dataset " + data + " --size 320 --bins 3 --no-progress " +
                              "--compat-zero-angle-empty --compat-blur-raw-angle " +
                              "--compat-exclude-border --compat-truncate-corners " +
                              "--compat-peak-ties --iou-method raster --out " + (dir / "maps"));
  ASSERT_EQ(r.status, 0) << r.out;
  const std::string csv = readFile(dir / "maps/reconstruction.csv");
  EXPECT_THAT(csv, HasSubstr("ggcnn,0.9600,0.9000,0.0100")) << csv;
  EXPECT_THAT(csv, HasSubstr("orange,1.0000,1.0000,1.0000")) << csv;
}

// A scenario's expect: block is judged after the run: met, exit 0 and "PASS" in summary.md; an
// impossible one (a held trial where no arm can reach), exit 1 naming the expectation.
TEST(Cli, RunJudgesTheScenariosExpectations) {
  TempDir dir;
  const std::string run_unreachable =
      "run " + std::string(ORANGESIM_SOURCE_DIR) + "/experiments/ci/unreachable.yaml --no-images";
  CommandResult r = run(run_unreachable + " --out " + (dir / "met"));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(readFile(dir / "met/summary.md"), HasSubstr("## Expectations: PASS (1 met, 0 not)"));
  r = run(run_unreachable + " --out " + (dir / "unmet") + " --set 'expect.held=[{min: 1}]'");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_THAT(r.out, HasSubstr("expectations not met"));
  EXPECT_THAT(r.out, HasSubstr("held >= 1 (all arms): 0 of 2"));
  EXPECT_THAT(readFile(dir / "unmet/summary.md"), HasSubstr("- FAIL held >= 1 (all arms): 0 of 2"));
  r = run(run_unreachable + " --out " + (dir / "bad") + " --set 'expect.never=[sim_eror]'");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_THAT(r.out, HasSubstr("'sim_eror' is not a trial outcome"));
}

TEST(Cli, SynthMapsAndEvalEndToEnd) {
  TempDir dir;
  const std::string data = dir / "data";
  CommandResult r =
      run("dataset synth --out " + data + " --images 6 --seed 3 --size 256 --no-progress");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("wrote 6 images"));

  r = run("maps --dataset " + data + " --out " + (dir / "maps") + " --pictures 1 --no-progress");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("ORANGE maps"));
  EXPECT_THAT(r.out, HasSubstr("images/s"));
  std::ifstream csv(dir / "maps/reconstruction.csv");
  std::string header, ggcnn, orange;
  std::getline(csv, header);
  std::getline(csv, ggcnn);
  std::getline(csv, orange);
  EXPECT_EQ(header, "representation,iou_0.25,iou_0.30,iou_0.50");
  EXPECT_THAT(ggcnn, ::testing::StartsWith("ggcnn,"));
  EXPECT_THAT(orange, ::testing::StartsWith("orange,"));
  EXPECT_TRUE(std::filesystem::exists(dir / "maps/reconstruction.md"));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir / "maps/pictures"),
                          std::filesystem::directory_iterator{}),
            1);

  // The annotations scored against themselves: every image is a hit.
  r = run("eval --dataset " + data + " --predictions " + data + " --per-image " +
          (dir / "per.csv"));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("100.00"));
  std::ifstream per(dir / "per.csv");
  std::string line;
  std::getline(per, line);
  EXPECT_EQ(line, "image,best_iou,angle_diff_deg");
  int rows = 0;
  while (std::getline(per, line)) {
    ++rows;
    EXPECT_THAT(line, HasSubstr(",1.000000,0.0000"));
  }
  EXPECT_EQ(rows, 6);
}

TEST(Cli, MalformedAnnotationIsOneLineErrorNamingFileAndLine) {
  TempDir dir;
  const std::string data = dir / "data";
  ASSERT_EQ(run("dataset synth --out " + data + " --images 2 --size 128 --no-progress").status, 0);
  std::string grasps;
  for (const auto& e : std::filesystem::recursive_directory_iterator(data)) {
    if (e.path().string().find("_grasps.txt") != std::string::npos) grasps = e.path().string();
  }
  std::ofstream(grasps, std::ios::app) << "12;oops;3;4;5\n";
  const CommandResult r = run("maps --dataset " + data + " --no-progress");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(lines(r.out), 1) << r.out;
  EXPECT_THAT(r.out, HasSubstr(grasps + ":"));
  EXPECT_THAT(r.out, HasSubstr("'oops'"));
}

// A used output folder is refused, losing nothing; --overwrite replaces it whole, so that no
// image of another seed stays beside the new ones.
TEST(Cli, SynthIntoAUsedFolderIsRefusedUnlessOverwriting) {
  TempDir dir;
  const std::string data = dir / "data";
  const std::string synth = "dataset synth --out " + data + " --size 128 --no-progress";
  ASSERT_EQ(run(synth + " --images 3 --seed 1").status, 0);
  std::ofstream(data + "/stale.txt") << "from before";
  CommandResult r = run(synth + " --images 2 --seed 2");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.out, HasSubstr(data + ": holds"));
  EXPECT_THAT(r.out, HasSubstr("pass --overwrite"));
  EXPECT_TRUE(std::filesystem::exists(data + "/stale.txt"));
  r = run(synth + " --images 2 --seed 2 --overwrite");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_FALSE(std::filesystem::exists(data + "/stale.txt"));
  int grasps = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(data))
    grasps += e.path().string().find("_grasps.txt") != std::string::npos;
  EXPECT_EQ(grasps, 2);
}

// Nothing to score is an error, not 0 %: a set whose grasp files are all empty, and predictions
// of which none is one of the set's images.
TEST(Cli, NothingToScoreIsAnError) {
  TempDir dir;
  const std::string data = dir / "data";
  ASSERT_EQ(run("dataset synth --out " + data + " --images 2 --size 128 --no-progress").status, 0);
  std::vector<std::string> grasps;
  for (const auto& e : std::filesystem::recursive_directory_iterator(data))
    if (e.path().string().find("_grasps.txt") != std::string::npos)
      grasps.push_back(e.path().string());
  const std::string predictions = dir / "predictions";
  std::filesystem::create_directories(predictions);
  std::ofstream(predictions + "/nothing_like_it_grasps.txt") << "10;10;0;20;10\n";
  CommandResult r = run("eval --dataset " + data + " --predictions " + predictions);
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.out, HasSubstr("none of its 2 images has a prediction in " + predictions));
  for (const std::string& g : grasps) std::ofstream(g, std::ios::trunc);
  r = run("maps --dataset " + data + " --no-progress");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.out, HasSubstr("no image with an annotated grasp to reconstruct (2 without)"));
  r = run("eval --dataset " + data + " --split all --no-progress");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.out, HasSubstr("no annotated image in the all split to score"));
}

TEST(Cli, HoldPrintsTheJudgesRecordAsJson) {
  const CommandResult r = run(std::string("hold ") + ORANGESIM_SOURCE_DIR +
                              "/experiments/hold/foam_brick_gripper.yaml");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("\"held\":true"));
  EXPECT_THAT(r.out, HasSubstr("\"reason\":\"held\""));
  EXPECT_THAT(r.out, HasSubstr("\"scenario\":\"foam_brick_gripper\""));
}

TEST(Cli, BrokenHoldScenarioIsOneLineErrorNamingTheKey) {
  TempDir dir;
  orangesim::testing::writeFile(
      dir / "s.yaml",
      "object: 061_foam_brick\nobject_position: [0.6, 0]\neffector: gripper\n"
      "grasp: {position: [0.6, 0, 0.8], approach: [0, 0, -1]}\n");
  const CommandResult r = run("hold " + (dir / "s.yaml"));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(lines(r.out), 1) << r.out;
  EXPECT_THAT(r.out, HasSubstr("s.yaml:4: key 'grasp.axis' is required"));
}

TEST(Cli, RenderWritesTheFiveFiles) {
  TempDir dir;
  const CommandResult r = run(std::string("render ") + ORANGESIM_SOURCE_DIR +
                              "/experiments/render/foam_brick_view.yaml --out " + (dir / "v") +
                              " --camera top --preview 64 --noise 5");
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* f :
       {"depth.tiff", "depth.png", "rgb.png", "seg.png", "camera.json", "preview.png"})
    EXPECT_TRUE(std::filesystem::exists(dir / ("v/" + std::string(f)))) << f;
}

TEST(Cli, RenderWithoutARobotHasNoHeadCamera) {
  TempDir dir;
  const std::string hold = std::string(ORANGESIM_SOURCE_DIR) + "/experiments/hold/mug_gripper.yaml";
  CommandResult r = run("render " + hold + " --out " + (dir / "v"));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(lines(r.out), 1) << r.out;
  EXPECT_THAT(r.out, HasSubstr("no robot in this scenario, so no head camera"));
  EXPECT_FALSE(std::filesystem::exists(dir / "v"));  // a failed render writes nothing
  r = run("render " + hold + " --out " + (dir / "v") + " --camera top");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir / "v/depth.tiff"));
}

// A machine without a usable EGL (here: glvnd finds no vendor) gets one line saying so.
TEST(Cli, RenderWithoutEglIsOneLineError) {
  TempDir dir;
  const CommandResult r = run(std::string("render ") + ORANGESIM_SOURCE_DIR +
                                  "/experiments/render/mug_view.yaml --out " + (dir / "v"),
                              "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(lines(r.out), 1) << r.out;
  EXPECT_THAT(r.out, HasSubstr("no headless OpenGL 3.3 context through EGL"));
}

// train -> eval -> predict -> ablation on a tiny dataset at S = 32: each writes what it says,
// an occupied model folder is refused, and a finished ablation is not run again.
TEST(Cli, TrainEvalPredictAndAblationEndToEnd) {
  TempDir dir;
  const std::string data = dir / "data", model = dir / "model";
  CommandResult r =
      run("dataset synth --out " + data + " --images 20 --seed 3 --size 128 --no-progress");
  ASSERT_EQ(r.status, 0) << r.out;
  const std::string train = "train --dataset " + data + " --size 32 --epochs 1 --threads 2 " +
                            "--no-progress --split 0.6,0.2 --out " + model;
  r = run(train);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("1 epochs run (1 epochs done)"));
  EXPECT_TRUE(std::filesystem::exists(model + "/train_log.jsonl"));
  r = run(train);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(lines(r.out), 1) << r.out;
  EXPECT_THAT(r.out, HasSubstr("already holds a model; pass --resume"));

  r = run("eval --dataset " + data + " --model " + model + " --no-progress --write-predictions " +
          (dir / "pred"));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("5 images of the test split"));  // 1 of the 4 objects
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir / "pred"),
                          std::filesystem::directory_iterator{}),
            5);
  r = run("eval --dataset " + data + " --model " + model + " --predictions " + (dir / "pred"));
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.out, HasSubstr("give either --model"));
  // The predictions' folder holds the last ones: refused before any image is scored, unless
  // --overwrite.
  const std::string write = "eval --dataset " + data + " --model " + model +
                            " --no-progress --write-predictions " + (dir / "pred");
  r = run(write);
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.out, HasSubstr("holds 5 entries already; pass --overwrite"));
  EXPECT_EQ(run(write + " --overwrite").status, 0);

  // Without --model, the shipped models/default of the project root; a clear error without one.
  const std::string root = dir / "root";
  r = run("eval --dataset " + data, "ORANGESIM_ROOT=" + root);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(lines(r.out), 1) << r.out;
  EXPECT_THAT(r.out,
              HasSubstr("no --model given and no shipped model at " + root + "/models/default"));
  std::filesystem::create_directories(root + "/models");
  std::filesystem::copy(model, root + "/models/default", std::filesystem::copy_options::recursive);
  r = run("eval --dataset " + data + " --no-progress", "ORANGESIM_ROOT=" + root);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr(root + "/models/default: 5 images of the test split"));

  r = run("predict --depth " + data + "/synth00000/0_synth00000_perfect_depth.tiff --model " +
          model + " --out " + (dir / "one"));
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* f : {"grasps.png", "maps.png", "grasps.json"})
    EXPECT_TRUE(std::filesystem::exists(dir / ("one/" + std::string(f)))) << f;

  orangesim::testing::writeFile(dir / "plan.yaml",
                                "dataset: " + data + "\nout: " + (dir / "ablation") +
                                    "\nbase: {size: 32, epochs: 1, threads: "
                                    "2, split: [0.6, 0.2]}\nvariants:\n  full: {paper_iou_25: "
                                    "94.71}\n  ggcnn_maps: {maps: ggcnn}\n");
  r = run("ablation " + (dir / "plan.yaml") + " --no-progress");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("| full |"));
  EXPECT_THAT(r.out, HasSubstr("94.71"));
  r = run("ablation " + (dir / "plan.yaml") + " --no-progress");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("ggcnn_maps done already"));
  orangesim::testing::writeFile(dir / "bad.yaml",
                                "dataset: x\nout: y\nvariants:\n  a: {binz: 3}\n");
  r = run("ablation " + (dir / "bad.yaml"));
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.out, HasSubstr("binz"));
}

// The trials' physics is the protocol's: recorded with the set, and a resume with other physics is
// refused.
TEST(Cli, GenerateRecordsItsTrialPhysics) {
  TempDir dir;
  const std::string data = dir / "sim";
  const std::string made = "dataset generate --out " + data +
                           " --views 1 --objects box --size 96 --centers 2 --angles 2 --jaws 2 "
                           "--no-progress";
  CommandResult r = run(made + " --images 1 --trial-rate 120 --trial-iterations 30");
  ASSERT_EQ(r.status, 0) << r.out;
  const std::string generation = orangesim::testing::readFile(data + "/generation.json");
  EXPECT_THAT(generation, HasSubstr("\"solver_iterations\": 30"));
  EXPECT_THAT(generation, HasSubstr("\"time_step\": 0.00833333"));
  r = run(made + " --images 2 --resume");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.out, HasSubstr("solver_iterations"));
  r = run(made + " --images 1 --trial-rate 10");
  EXPECT_NE(r.status, 0);
  EXPECT_THAT(r.out, HasSubstr("--trial-rate"));
}

// --log-candidates writes each candidate's rectangle and outcome; dataset draw --candidates
// pictures them, and says so when there is no log to draw or a log line is not a candidate.
TEST(Cli, DrawPicturesTheCandidatesOfTheirLog) {
  TempDir dir;
  const std::string data = dir / "sim", pictures = dir / "pictures";
  CommandResult r = run("dataset generate --out " + data +
                        " --images 1 --views 1 --objects box --size 128 --centers 4 --angles 2 "
                        "--jaws 2 --no-progress --log-candidates");
  ASSERT_EQ(r.status, 0) << r.out;
  const std::string log = std::string(dir / "sim/00000_box/0_00000_box_candidates.jsonl");
  const std::string logged = readFile(log);
  const std::string first = logged.substr(0, logged.find('\n'));
  EXPECT_THAT(first, HasSubstr("\"center_px\""));
  EXPECT_THAT(first, HasSubstr("\"opening_px\""));
  r = run("dataset draw --candidates --dataset " + data + " --out " + pictures);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("(1 with their candidates)"));
  EXPECT_TRUE(std::filesystem::exists(pictures + "/0_00000_box_candidates.png"));
  // A used folder is refused, and --overwrite draws into it afresh.
  r = run("dataset draw --candidates --dataset " + data + " --out " + pictures);
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.out, HasSubstr("pass --overwrite"));
  std::ofstream(log, std::ios::app) << "{\"angle_rad\": 0.1}\n";
  r = run("dataset draw --candidates --dataset " + data + " --out " + pictures + " --overwrite");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_THAT(r.out, HasSubstr("0_00000_box_candidates.jsonl:"));
  std::filesystem::remove(log);
  r = run("dataset draw --candidates --dataset " + data + " --out " + pictures + " --overwrite");
  EXPECT_NE(r.status, 0);
  EXPECT_THAT(r.out, HasSubstr("--log-candidates"));
}

// The simulator's dataset, the grasp test of a model trained on it, the oracle and the errors.
TEST(Cli, GenerateTrainAndSgtEndToEnd) {
  TempDir dir;
  const std::string data = dir / "sim", model = dir / "model";
  CommandResult r = run("dataset generate --out " + data +
                        " --images 4 --views 1 --objects box,cylinder --size 128 --centers 4 "
                        "--angles 2 --jaws 2 --jobs 2 --no-progress");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("4 images of 4 objects (4 made now, 0 before)"));
  EXPECT_THAT(r.out, HasSubstr("executed grasps"));
  EXPECT_THAT(r.out, HasSubstr("per core-minute (2 processes)"));
  r = run("dataset generate --out " + data + " --images 4 --no-progress");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.out, HasSubstr("pass --resume"));
  r = run("dataset generate --out " + data +
          " --images 4 --views 1 --objects box,cylinder --size 128 --centers 4 --angles 2 "
          "--jaws 2 --jobs 2 --no-progress --resume");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("complete already (4 images of 4 objects)"));
  r = run("dataset generate --out " + data + " --images 4 --objects box,cube --no-progress");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(lines(r.out), 1) << r.out;
  EXPECT_THAT(r.out, HasSubstr("unknown object family 'cube'"));
  r = run("dataset generate --out " + (dir / "other") + " --images 1 --approach sideways");
  EXPECT_NE(r.status, 0);
  EXPECT_EQ(lines(r.out), 1) << r.out;
  EXPECT_THAT(r.out, HasSubstr("--approach"));
  r = run("dataset draw --dataset " + data + " --out " + (dir / "pictures") + " --count 9");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("drew 4 images"));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir / "pictures"),
                          std::filesystem::directory_iterator()),
            4);

  r = run("sgt --dataset " + data + " --oracle --split all --no-progress --out " + (dir / "o"));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("| all | 4 |"));
  EXPECT_TRUE(std::filesystem::exists(dir / "o/sgt.jsonl"));
  // A model that crops by metres: each image's focal length comes from its scene file.
  r = run("train --dataset " + data + " --size 32 --extent 0.3 --epochs 1 --threads 2 " +
          "--no-progress --split 0.5,0.25 --out " + model);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("from the centred 0.300 m of each image"));
  EXPECT_THAT(orangesim::testing::readFile(model + "/card.json"),
              HasSubstr("\"input_extent_m\": 0.3"));
  r = run("eval --dataset " + data + " --model " + model + " --split all --no-progress");
  ASSERT_EQ(r.status, 0) << r.out;
  r = run("sgt --dataset " + data + " --model " + model + " --no-progress");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("| model "));
  EXPECT_THAT(r.out, HasSubstr("1 images of the test split"));
  r = run("sgt --dataset " + data + " --oracle --model " + model);
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.out, HasSubstr("at most one of --model, --predictions and --oracle"));
  // A comparison plan with the SGT: two seeds of one model, their spread, the oracle beside them;
  // a second run reuses every result.
  orangesim::testing::writeFile(
      dir / "compare.yaml",
      "dataset: " + data + "\nout: " + (dir / "compare") +
          "\nsgt_images: 1\nbase: {size: 32, extent: 0.3, depth: perfect, epochs: 1, threads: 2, "
          "split: [0.5, 0.25]}\nvariants:\n  a_s1: {group: a}\n  a_s2: {group: a, seed: 2}\n");
  r = run("ablation " + (dir / "compare.yaml") + " --no-progress");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("SGT (%, 1 images)"));
  EXPECT_THAT(r.out, HasSubstr("The annotations' first grasp (the SGT's oracle): "));
  EXPECT_THAT(r.out, HasSubstr("| a | 2 |"));
  for (const char* f :
       {"compare/a_s2/sgt.jsonl", "compare/oracle/sgt.jsonl", "compare/oracle_moved/sgt.jsonl"})
    EXPECT_EQ(lines(orangesim::testing::readFile(dir / f)), 1) << f;
  r = run("ablation " + (dir / "compare.yaml") + " --no-progress");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("SGT of " + (dir / "compare/a_s2") + " done already"));
  EXPECT_THAT(r.out, HasSubstr("SGT of " + (dir / "compare/oracle") + " done already"));
  // No method: the shipped model (here a project root without one).
  r = run("sgt --dataset " + data, "ORANGESIM_ROOT=" + (dir / "root"));
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.out, HasSubstr("no --model given and no shipped model"));
}

// The shipped model (models/default, what commands run without --model) on objects it never saw:
// a fresh seed's boxes, cylinders, spheres and ellipsoids seen from above. Its best grasp per
// image is executed in the simulator. Measured: 10 of 24 succeed (docs/RESULTS.md), a model
// trained for one epoch on 16 images 0 of 24; a broken or untrained model fails this.
TEST(Cli, ShippedModelGraspsNewObjects) {
  constexpr int kShippedModelMinSuccesses = 6;  // of 24
  TempDir dir;
  const std::string data = dir / "sim";
  CommandResult r = run("dataset generate --out " + data +
                        " --images 24 --views 1 --objects box,cylinder,sphere,ellipsoid --size 320 "
                        "--fov 35 --centers 2 --angles 2 --jaws 2 --seed 77 --no-progress");
  ASSERT_EQ(r.status, 0) << r.out;
  r = run("sgt --dataset " + data + " --split all --threads 1 --no-progress");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("models/default"));
  std::istringstream table(r.out.substr(r.out.find("| all |")));
  std::string bar, all;
  int images = 0, successes = 0;
  table >> bar >> all >> bar >> images >> bar >> successes;
  EXPECT_EQ(images, 24) << r.out;
  EXPECT_GE(successes, kShippedModelMinSuccesses) << r.out;
}

// The reasons trials.jsonl may give, and how many trials of each a results folder holds.
std::map<std::string, int> trialReasons(const std::string& trials_jsonl, int* held = nullptr) {
  std::ifstream in(trials_jsonl);
  std::map<std::string, int> reasons;
  for (std::string line; std::getline(in, line);) {
    const std::size_t at = line.find("\"reason\":\"");
    if (at == std::string::npos) continue;
    const std::size_t start = at + 10;
    reasons[line.substr(start, line.find('"', start) - start)]++;
    if (held && line.find("\"success\":true") != std::string::npos) ++*held;
  }
  return reasons;
}

const std::set<std::string> kTrialReasons{"held",    "no_feasible_grasp", "plan_failed",
                                          "missed",  "knocked_off",       "slipped",
                                          "dropped", "sim_error"};

// experiments/ci/one_object.yaml: one trial per arm end to end (camera, shipped model, planner,
// physics) with a known outcome each, the summary beside the paper's table, and --resume.
TEST(Cli, RunOneObjectPerArmWritesTrialsAndResumes) {
  TempDir dir;
  const std::string out = dir / "one";
  const std::string cmd =
      "run " + std::string(ORANGESIM_SOURCE_DIR) + "/experiments/ci/one_object.yaml --out " + out;
  CommandResult r = run(cmd);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("| 016_pear |"));
  EXPECT_THAT(r.out, HasSubstr("trial 2/2"));
  const auto reasons = trialReasons(out + "/trials.jsonl");
  int trials = 0;
  for (const auto& [reason, n] : reasons) {
    EXPECT_TRUE(kTrialReasons.count(reason)) << reason;
    trials += n;
  }
  EXPECT_EQ(trials, 2);
  // The gripper holds the pear: it did in each of the YCB experiment's five trials and in this
  // file's seeds 1 to 3.
  // The hand's trial, the longer one, runs first (one process: the lines in the run's order).
  const std::string records = readFile(out + "/trials.jsonl");
  EXPECT_THAT(records.substr(0, records.find('\n')), HasSubstr("\"arm\":\"right\""));
  std::istringstream jsonl(records);
  std::string left;
  for (std::string line; std::getline(jsonl, line);)
    if (line.find("\"arm\":\"left\"") != std::string::npos) left = line;
  ASSERT_FALSE(left.empty());
  EXPECT_THAT(left, HasSubstr("\"reason\":\"held\""));
  EXPECT_TRUE(std::filesystem::exists(out + "/summary.csv"));
  EXPECT_TRUE(std::filesystem::exists(out + "/images/016_pear_left_0_grasps.png"));
  EXPECT_TRUE(std::filesystem::exists(out + "/images/016_pear_right_0_final.png"));
  // Again: the folder holds the trials; --resume has nothing left to do.
  r = run(cmd);
  EXPECT_NE(r.status, 0);
  EXPECT_THAT(r.out, HasSubstr("--resume"));
  r = run(cmd + " --resume");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("0 trials to run"));
  EXPECT_EQ(lines(readFile(out + "/trials.jsonl")), 2);
  r = run(cmd + " --resume --seed 9");
  EXPECT_EQ(r.status, 2);  // a refusal, as bad input
  EXPECT_THAT(r.out, HasSubstr("run.json: made by another run: seed is 1 there, 9 here"));
  // Another experiment, or the same with other settings, is refused too, and writes nothing.
  r = run("run " + std::string(ORANGESIM_SOURCE_DIR) + "/experiments/ci/unreachable.yaml --out " +
          out + " --resume");
  EXPECT_NE(r.status, 0);
  EXPECT_THAT(r.out, HasSubstr("made by another run: experiment is \"one_object\" there, "
                               "\"unreachable\" here"));
  r = run(cmd + " --resume --set object_friction=0.2");
  EXPECT_NE(r.status, 0);
  EXPECT_THAT(r.out, HasSubstr("made by another run: digest is"));
  EXPECT_EQ(lines(readFile(out + "/trials.jsonl")), 2);
}

// experiments/ci/unreachable.yaml: the object beyond both arms' reach.
TEST(Cli, RunUnreachableObjectHasNoFeasibleGrasp) {
  TempDir dir;
  const CommandResult r =
      run("run " + std::string(ORANGESIM_SOURCE_DIR) +
          "/experiments/ci/unreachable.yaml --no-images --out " + std::string(dir / "far"));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(trialReasons(std::string(dir / "far") + "/trials.jsonl"),
            (std::map<std::string, int>{{"no_feasible_grasp", 2}}));
  const std::string trials = readFile(std::string(dir / "far") + "/trials.jsonl");
  EXPECT_THAT(trials, Not(HasSubstr("\"feasible\":true")));
  EXPECT_THAT(trials, Not(HasSubstr("\"executed_bin\":0")));
  EXPECT_THAT(trials, Not(HasSubstr("\"executed_bin\":1")));
  EXPECT_THAT(trials, Not(HasSubstr("\"executed_bin\":2")));
}

// experiments/ci/low_friction.yaml: with friction 0.01 nothing is held, on two worker processes.
TEST(Cli, RunNearZeroFrictionHoldsNothing) {
  TempDir dir;
  const CommandResult r = run("run " + std::string(ORANGESIM_SOURCE_DIR) +
                              "/experiments/ci/low_friction.yaml --jobs 2 --no-images --out " +
                              std::string(dir / "slippery"));
  ASSERT_EQ(r.status, 0) << r.out;
  int held = 0;
  const auto reasons = trialReasons(std::string(dir / "slippery") + "/trials.jsonl", &held);
  int trials = 0;
  for (const auto& [reason, n] : reasons) trials += n;
  EXPECT_EQ(trials, 2);
  EXPECT_EQ(held, 0);
  EXPECT_EQ(reasons.count("held"), 0u);
}

}  // namespace
