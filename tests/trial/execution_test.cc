// The one execution sequence: close for the time given or until the fingers stop, tell what
// touches, let the caller end the grasp after closing, else lift and judge, in that order.
#include "trial/execution.h"

#include <memory>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>

#include "core/log.h"
#include "sim/scene.h"

namespace orangesim::trial {
namespace {

// A can standing on a table: the table plays the effector (it touches the can's bottom).
std::unique_ptr<sim::World> canOnTable() {
  sim::SceneDescription d;
  d.boxes.push_back(sim::sceneBox("table", {1, 1, 0.1}, poseAt(0, 0, -0.05)));
  d.bodies.push_back(sim::sceneBody(
      "object", std::string(ORANGESIM_SOURCE_DIR) + "/objects/001_chips_can/001_chips_can.urdf",
      poseAt(0, 0, 0.001)));
  auto world = sim::SceneModel(d).build();
  world->stepFor(0.3);
  return world;
}

GraspSequence logged(std::vector<std::string>& log) {
  GraspSequence g;
  g.effector_body = "table";
  g.close = [&log] { log.push_back("close"); };
  g.close_time = 0.25;
  g.lift = [&log] { log.push_back("lift"); };
  g.judge = [&log] {
    log.push_back("judge");
    return Verdict{true, "held", ""};
  };
  return g;
}

// What a traced phase says: how far the object moved, where it lies in the tool frame, and what
// touches it how hard (the resting can: its weight on the table) and where.
TEST(Execution, ATracedPhaseSaysWhatTouchesTheObjectHowHardAndWhere) {
  const auto world = canOnTable();
  const sim::Body& can = world->body("object");
  const Eigen::Vector3d start = can.linkPose(-1).translation() - Eigen::Vector3d(0.01, 0, 0);
  std::ostringstream out;
  auto sink = std::make_shared<spdlog::sinks::ostream_sink_mt>(out);
  log().sinks().push_back(sink);
  tracePhase(*world, can, "settle", start, poseAt(0, 0, 0.5), "can trial 0");
  log().sinks().pop_back();
  const std::string line = out.str();
  EXPECT_THAT(line, ::testing::HasSubstr("can trial 0: t ="));
  EXPECT_THAT(line, ::testing::HasSubstr("after settle"));
  EXPECT_THAT(line, ::testing::HasSubstr("object moved (+0.010, +0.000, +0.000) m"));
  EXPECT_THAT(line, ::testing::HasSubstr("0.000, -0.500) m; touching"));  // the tool 0.5 m up
  // 0.205 kg on the table: 2.0 N, at the table top, half a metre under the tool frame.
  std::smatch m;
  ASSERT_TRUE(std::regex_search(line, m,
                                std::regex(R"(table/ ([0-9.]+) N at \(([-+0-9.]+), )"
                                           R"(([-+0-9.]+), ([-+0-9.]+)\))")))
      << line;
  EXPECT_NEAR(std::stod(m[1]), 0.205 * 9.81, 0.2);
  EXPECT_NEAR(std::stod(m[4]), -0.5, 0.002);
}

TEST(Execution, ClosesLiftsAndJudgesInOrder) {
  const auto world = canOnTable();
  std::vector<std::string> log;
  const double t0 = world->time();
  const Execution e = executeGrasp(*world, world->body("object"), logged(log));
  EXPECT_EQ(log, (std::vector<std::string>{"close", "lift", "judge"}));
  EXPECT_NEAR(world->time() - t0, 0.25, 1e-9);
  EXPECT_TRUE(e.closing.touching);
  EXPECT_LT(e.closing.pushed, 1e-3);
  EXPECT_TRUE(e.lifted);
  EXPECT_TRUE(e.verdict.success);
}

TEST(Execution, AVerdictAfterClosingEndsTheGrasp) {
  const auto world = canOnTable();
  std::vector<std::string> log;
  GraspSequence g = logged(log);
  g.counts = [](const std::string&) { return false; };  // no link of the "effector" counts
  g.after_close = [](const Closing& c) -> std::optional<Verdict> {
    if (c.touching) return std::nullopt;
    return Verdict{false, "missed", "nothing touches"};
  };
  const Execution e = executeGrasp(*world, world->body("object"), g);
  EXPECT_EQ(log, std::vector<std::string>{"close"});
  EXPECT_FALSE(e.closing.touching);
  EXPECT_FALSE(e.lifted);
  EXPECT_EQ(e.verdict.reason, "missed");
}

TEST(Execution, FingersThatStopEndTheClosingEarly) {
  const auto world = canOnTable();
  std::vector<std::string> log;
  GraspSequence g = logged(log);
  g.close_time = 2.0;
  g.finger_position = [] { return 0.02; };  // never moves: stopped from the start
  const double t0 = world->time();
  executeGrasp(*world, world->body("object"), g);
  const double dt = world->settings().time_step;
  EXPECT_NEAR(world->time() - t0, std::lround(0.05 / dt) * dt, 1e-9);
}

}  // namespace
}  // namespace orangesim::trial
