// trial: how each arm of the robot turns an image grasp into a grasp in the world: its
// pre-grasp distances, its placement geometry (trial/placement.h), what its approach follows,
// and, for the hand, where its grasp frame sits; and the TCP pose of the arm's own end effector
// for a grasp given in the gripper's convention.
#pragma once

#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include "core/pose.h"
#include "grasp/rectangle.h"
#include "render/camera.h"
#include "scene/effector.h"
#include "trial/placement.h"

namespace orangesim::trial {

struct ArmGraspSettings {
  double pregrasp = 0.20;      // m back along the approach (ROBOT.md: gripper 0.20, hand 0.10)
  double min_pregrasp = 0.12;  // m, tried when the first is out of reach (ROBOT.md's minimum)
  // How the TCP is placed from the depth: how far beyond the surface, how far the fingers reach
  // beyond the TCP, the widest opening.
  PlacementOptions placement;
  // What the approach follows, the opening margin and the side wrap's heights; floor_z is the
  // table's, set per trial. Defaults: along the ray, 1.5 cm margin, the side wrap 6 cm up.
  GraspPlacement aim{0, ApproachAxis::kRay, 0.015, 0.06};
  // m the hand's grasp frame moves along its closing axis (towards the fingers) so that the
  // object sits deeper in the hand, towards the thumb: with the object centred on the frame the
  // fingertips alone reached it, 1.5 cm deeper the hand on the arm held the chips can.
  double palm_shift = 0;
  // m the grasp point lies from the middle of the hand's palm towards its thumb's edge (along the
  // fingers' row, the grasp frame's -z): the thumb stands 3.8 cm from the middle, so an object
  // narrower than the palm, centred on the frame, is met by the fingers and missed by the thumb.
  double thumb_shift = 0;
  // m: a rectangle whose centre the depth shows less than this above the table top is centred on
  // the table, not on the object, and is not placed (0: any centre). The robot knows its table's
  // height as it knows the floor the pads must clear.
  double min_centre_height = 0;
};
ArmGraspSettings defaultGraspSettings(scene::Effector e);

// `rect` placed for an arm with its settings over the table top at `floor_z` (m); empty when it
// cannot be, with the reason in `why_not` ("not_placed: ...").
std::optional<PlacedGrasp> placeForArm(const grasp::GraspRect& rect, const cv::Mat& depth,
                                       const render::Camera& camera, const ArmGraspSettings& s,
                                       double floor_z, std::string& why_not);

// The arm's TCP pose that executes a grasp given in the gripper's convention (x approach, y
// closing). The hand's grasp frame has the approach along y (out of the palm) and squeezes along
// x (fingers against the thumb), so its x takes the closing direction, moved by `palm_shift`
// along it, and by `thumb_shift` along +z, which puts the grasp point that much nearer the
// thumb's edge of the palm (-z).
Pose effectorPose(scene::Effector e, const Pose& gripper_tcp, double palm_shift,
                  double thumb_shift = 0);

// The same grasp turned half a turn about its approach: the gripper's fingers swap sides, the
// hand's thumb goes to the other side. Either may be the one the arm reaches.
Pose flipped(const Pose& gripper_tcp);

}  // namespace orangesim::trial
