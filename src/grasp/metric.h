// grasp: the rectangle metric of Jacquard and Cornell — rotated-rectangle IoU (exact polygon
// clipping, or the pixel-counting variant the reference code uses), the success rule (any
// ground-truth rectangle within 30 degrees and above an IoU threshold) and accuracy tallies.
#pragma once

#include <array>
#include <vector>

#include "grasp/rectangle.h"

namespace orangesim::grasp {

// Exact IoU of two rectangles: area of the clipped polygon over the area of the union.
double iouExact(const GraspRect& a, const GraspRect& b);

// The reference code's IoU: counts integer pixels inside each rectangle (as the map builders
// draw them); pixels at negative coordinates are dropped, nothing is clipped at the far edges.
double iouRaster(const GraspRect& a, const GraspRect& b);
// The same for two convex quadrilaterals as given (GG-CNN's truncated ground truth is one: its
// integer corners are no longer a rectangle's).
double iouRaster(const Corners& a, const Corners& b);

enum class IouMethod { kExact, kRaster };

// How an IoU is compared with a threshold t.
enum class HitRule {
  kStrict,      // IoU > t (Jacquard and GG-CNN; the default)
  kInclusive,   // IoU >= t
  kOrangeFloor  // floor(100 IoU) >= 100 t, as ORANGE's evaluation code does
};

struct MatchOptions {
  double max_angle = kPi / 6;  // radians: ground truths further apart in angle never match
  IouMethod iou = IouMethod::kExact;
  // GG-CNN: score against the ground truth's corners truncated to integers (the prediction's
  // are left as they are, as in GG-CNN's code).
  bool compat_truncate_corners = false;
};

// The best ground-truth match of a prediction. `index` is -1 when no ground truth is within
// the angle limit; `angle_diff` is then the smallest angle difference to any ground truth
// (radians; 0 when there is no ground truth at all).
struct Match {
  double best_iou = 0.0;
  double angle_diff = 0.0;
  int index = -1;
};

Match bestMatch(const GraspRect& prediction, const std::vector<GraspRect>& truth,
                const MatchOptions& options = {});

bool isHit(double iou, double threshold, HitRule rule = HitRule::kStrict);

// Accuracy at IoU 0.25, 0.30 and 0.50 over images (one prediction each).
struct Accuracy {
  static constexpr std::array<double, 3> kThresholds{0.25, 0.30, 0.50};
  std::array<long, 3> hits{0, 0, 0};
  long images = 0;

  void add(double best_iou, HitRule rule = HitRule::kStrict);
  double fraction(std::size_t i) const { return images ? double(hits[i]) / double(images) : 0.0; }
};

}  // namespace orangesim::grasp
