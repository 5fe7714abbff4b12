// Jacquard's simulated grasp trial with the free gripper: a grasp across the foam brick from above
// carries it to the new place; one beside it misses, and the pre-check says it cannot touch it;
// the same grasp twice gives the same outcome; a jaw that was not prepared is an error.
#include "dataset/annotation_trial.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "testutil/error_of.h"

namespace orangesim::dataset {
namespace {

const std::string kRoot = ORANGESIM_SOURCE_DIR;

// The 5 x 7.5 x 5 cm brick standing on the plane at the origin.
TrialScene brick() {
  return {kRoot + "/objects/061_foam_brick/061_foam_brick.urdf", poseAt(0, 0, 0.0005), 1.0, {}};
}

// Down onto (x, y) with the pads' tips (5.5 cm below the tool frame) 4 mm above the plane, closing
// along world x (the brick's 5 cm side).
trial::PlacedGrasp downAt(double x, double y) {
  trial::PlacedGrasp g;
  g.tcp = poseAt(x, y, 0.059);
  Eigen::Matrix3d r;
  r.col(0) = -Eigen::Vector3d::UnitZ();
  r.col(1) = Eigen::Vector3d::UnitX();
  r.col(2) = r.col(0).cross(r.col(1));
  g.tcp.linear() = r;
  g.opening = 0.08;
  return g;
}

TEST(AnnotationTrial, AGraspAcrossTheBrickCarriesIt) {
  const GraspTrials trials(brick(), kRoot, GraspTrialSettings{}, {2});
  const TrialOutcome t = trials.run(downAt(0, 0), 2);
  EXPECT_TRUE(t.success) << t.reason << ": " << t.detail;
  EXPECT_EQ(t.reason, "success");
  EXPECT_GT(t.lifted, 0.03);
  EXPECT_LT(t.place_error, 0.03);
  EXPECT_GT(t.steps, 0);
  const TrialOutcome again = trials.run(downAt(0, 0), 2);
  EXPECT_EQ(again.lifted, t.lifted);  // a fresh world each time, the same numbers
}

// On a table whose edge is 2 cm behind the brick's back face (world -x, where the carry does not
// go) the same grasp carries it as on the plane; the floor is the table's height below.
TEST(AnnotationTrial, OnATableTheBrickIsCarriedAwayFromItsEdge) {
  TrialScene scene = brick();
  TableTop t;
  t.size = Eigen::Vector2d(0.6, 0.8);
  t.center = Eigen::Vector2d(-0.045 + 0.3, 0);  // the edge at -4.5 cm, the brick's face at -2.5
  t.yaw = 0;
  t.height = 0.5;
  scene.table = t;
  const sim::SceneDescription d = planeScene(scene, sim::WorldSettings{});
  ASSERT_EQ(d.boxes.size(), 2u);
  EXPECT_EQ(d.boxes[0].name, "table");
  EXPECT_EQ(d.boxes[1].name, "floor");
  EXPECT_NEAR(d.boxes[1].pose.translation().z() + d.boxes[1].size.z() / 2, -0.5, 1e-12);
  const GraspTrials trials(scene, kRoot, GraspTrialSettings{}, {2});
  const TrialOutcome on_table = trials.run(downAt(0, 0), 2);
  // Held up by the table: without it the brick would have fallen to the floor before the
  // gripper came down.
  EXPECT_TRUE(on_table.success) << on_table.reason << ": " << on_table.detail;
  scene.table->center.x() = 2;  // the table away, the floor under the brick
  EXPECT_EQ(GraspTrials(scene, kRoot, GraspTrialSettings{}, {2}).run(downAt(0, 0), 2).reason,
            "missed");
}

TEST(AnnotationTrial, AGraspBesideTheBrickMisses) {
  const GraspTrials trials(brick(), kRoot, GraspTrialSettings{}, {2});
  const TrialOutcome t = trials.run(downAt(0.3, 0.3), 2);
  EXPECT_FALSE(t.success);
  EXPECT_EQ(t.reason, "missed");
  EXPECT_THAT(t.detail, ::testing::HasSubstr("no finger touches"));
}

// The pre-check: the gripper that comes down across the brick touches it; one 30 cm beside it
// touches nothing (and the trial says "missed"). A finger whose outer face passes 2 mm beside the
// brick's face all the way down, closing away from it, is within the 3 mm margin; 4 mm is not.
TEST(AnnotationTrial, ThePreCheckSaysWhetherTheGripperCanTouchTheObject) {
  const GraspTrials trials(brick(), kRoot, GraspTrialSettings{}, {2});
  EXPECT_TRUE(trials.reach(downAt(0, 0), 2).touchable);
  EXPECT_FALSE(trials.reach(downAt(0.3, 0.3), 2).touchable);
  EXPECT_EQ(trials.run(downAt(0.3, 0.3), 2).reason, "missed");
  // The brick's faces at x = +-2.5 cm. With a 1 cm opening the -x finger (1 cm thick) spans
  // x = tcp - 1.5 cm to tcp - 0.5 cm.
  auto beside = [](double gap) {
    trial::PlacedGrasp g = downAt(0.025 + gap + 0.015, 0);
    g.opening = 0.01;
    return g;
  };
  EXPECT_TRUE(trials.reach(beside(0.002), 2).touchable);
  EXPECT_FALSE(trials.reach(beside(0.004), 2).touchable);
  EXPECT_THAT(testing::errorOf([&] { trials.reach(downAt(0, 0), 4); }),
              ::testing::HasSubstr("4 cm"));
}

TEST(AnnotationTrial, AJawNotPreparedIsAnError) {
  const GraspTrials trials(brick(), kRoot, GraspTrialSettings{}, {2});
  EXPECT_THAT(testing::errorOf([&] { trials.run(downAt(0, 0), 4); }), ::testing::HasSubstr("4 cm"));
  EXPECT_THAT(testing::errorOf([&] { GraspTrials(brick(), kRoot, GraspTrialSettings{}, {5}); }),
              ::testing::HasSubstr("5 cm"));
  const sim::SceneDescription d = planeScene(brick(), sim::WorldSettings{});
  ASSERT_EQ(d.boxes.size(), 1u);
  EXPECT_EQ(d.bodies.front().name, "object");
}

}  // namespace
}  // namespace orangesim::dataset
