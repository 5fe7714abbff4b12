// trial: grasp placement, an image grasp (a rectangle in a depth image's pixels: a prediction or
// an annotation) turned into the world pose and opening of the gripper that executes it. The
// approach follows the optical axis (the dataset's protocol), the camera ray through the centre,
// the surface normal there, comes straight down whatever the camera, or comes level from the side
// (the hand's power grasp); the pads are kept clear of what the depth shows under them and of the
// floor. Pure geometry on the depth image: nothing here touches the physics.
#pragma once

#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include "core/pose.h"
#include "grasp/rectangle.h"
#include "render/camera.h"

namespace orangesim::trial {

// The gripper's geometry as placement needs it.
struct PlacementOptions {
  double max_opening = 0.09;       // m, the gripper's stroke
  double descent = 0.02;           // m: the TCP goes this far beyond the surface at the centre
  double pad_reach = 0.055;        // m: the pads reach this far beyond the TCP along the approach
  double plane_clearance = 0.003;  // m: the pads' tips stay this far above the floor
  // m: the pads' extent across the closing plane (along approach x closing). A tilted approach
  // turns it towards the floor: the robot gripper's 5 cm fingers, 45 degrees down, reach 1.8 cm
  // below their tips' centre line. 0: thin pads (the dataset protocol's, which keeps its
  // placements as they were).
  double pad_width = 0;
};

enum class ApproachAxis {
  kOpticalAxis,
  kRay,
  // Into the surface, against the normal of a plane fitted to the depth within 1.5 cm of the
  // centre: a side grasp on a can's wall, a top grasp on its lid. The ray where too little of
  // the surface is seen.
  kSurfaceNormal,
  // Level, along the ray's horizontal part, into the object's front at half its height below the
  // centre's surface point (from the depth and floor_z; at least side_clearance above the
  // floor), the closing level too: the side wrap of a power grasp, where the free hand holds
  // the YCB objects. The rectangle gives the place and the opening; its angle is not used.
  // Objects too low for that are wrapped pitched down (GraspPlacement::low_pitch).
  kSide,
  // Straight down (world -z) whatever the camera, the closing level: the rectangle's ends, where
  // their rays meet the level plane through the centre's surface point, give the closing
  // direction and the opening, so that every view of a grasp that sees its centre places it
  // alike. A table-top grasp from above, as the dataset's straight-down views annotate it.
  kVertical,
  // The closing level as for kVertical, the approach the optical axis turned (about the closing
  // line's normal) as little as a level closing needs: a parallel grip squeezes a table-top
  // object level. From straight above it is the optical axis; from a tilted camera, a grasp
  // across the image's rows keeps the camera's slant and one along its columns comes down
  // vertically. The pads' paths are marched through what the depth shows.
  kLevel,
};

// "axis", "ray", "normal", "side", "vertical", "level": the names files and flags use.
std::string toString(ApproachAxis approach);
// The approach a name stands for; nullopt for a name that is none (the caller's error says where).
std::optional<ApproachAxis> approachAxisNamed(const std::string& name);

// Where the floor is and what the approach follows.
struct GraspPlacement {
  double floor_z = 0;  // m, world height of the surface the object stands on
  ApproachAxis approach = ApproachAxis::kOpticalAxis;
  // m added on each side of the rectangle's opening (within max_opening): a robot opens wider
  // than a regressed width, which errs short, so that its pads come down clear of the material.
  double opening_margin = 0;
  double side_clearance = 0.05;  // m, kSide: the TCP's least height above the floor
  // kSide: the wrap's height above the floor, as a fraction of the height of the surface point
  // seen at the rectangle's centre (0.5: halfway up there; 0: as low as side_clearance allows).
  double side_height = 0.5;
  // kSide: move the wrap sideways to the middle of what the depth shows at its height, instead of
  // wrapping through the rectangle's centre (trial/placement.cc, centredStart).
  bool side_centring = false;
  // kSide on an object too low to be wrapped level (the highest point seen
  // within 5 cm of the centre under twice side_clearance): the approach pitches down by
  // low_pitch (rad; 0 keeps it level), the closing stays level, and the TCP may come down to
  // low_clearance above the floor.
  double low_pitch = 0;
  double low_clearance = 0.04;
  // kSide on an object too low to be wrapped level: come straight down over it instead, as
  // kVertical places a grasp (the rectangle's angle gives the closing), the palm on its top.
  // Takes the place of low_pitch.
  bool low_from_above = false;
};

// A grasp in the world, in the gripper's convention.
struct PlacedGrasp {
  Pose tcp = Pose::Identity();  // x = approach direction, y = closing direction (world)
  double opening = 0.09;        // m between the pads before closing (at most the stroke)
};

// The world grasp that executes `rect` seen by `camera` over `depth` (CV_32F metres, 0 where
// nothing): the approach to `options.descent` beyond the depth at the centre (the median of the
// valid depths around it), less where the depth under the pads shows something they would hit
// first, and kept clear of the floor. Returns false when the centre has no valid depth, the pads
// could not reach 1 cm down the material, or (kSide) the level line meets no front.
bool graspFromRect(const grasp::GraspRect& rect, const cv::Mat& depth, const render::Camera& camera,
                   const PlacementOptions& options, PlacedGrasp& out,
                   const GraspPlacement& placement = {});

// The image direction (column, row) of a rectangle's opening axis (grasp/rectangle.h: the angle
// runs from the column axis towards negative rows).
Eigen::Vector2d openingDirection(double angle);

// depth(row, col), or 0 outside the image.
float depthAt(const cv::Mat& depth, int row, int col);

// The depth graspFromRect reads at a rectangle's centre (row, col): the median of the valid
// depths within 2 pixels; 0 if none.
double centreDepth(const cv::Mat& depth, double row, double col);
// The world point `d` m deep (along the optical axis) through the centre of `rect`'s centre pixel.
Eigen::Vector3d centrePoint(const grasp::GraspRect& rect, const render::Camera& camera, double d);

}  // namespace orangesim::trial
