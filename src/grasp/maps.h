// grasp: ground-truth grasp maps built from annotated rectangles — the GG-CNN baseline maps and
// ORANGE's augmented per-bin maps (ORANGE.md "Ground-truth maps") — with every option the
// paper's ablation needs. Maps are CV_32F images of S x S, one per channel.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "grasp/rasterize.h"
#include "grasp/rectangle.h"

namespace orangesim::grasp {

// Of the annotation lines that share a grasp (centre, angle, opening), which jaw size to draw.
enum class JawChoice { kSmallest, kLargest };
JawChoice parseJawChoice(const std::string& name);  // "smallest", "largest"; throws Error
std::string toString(JawChoice jaw);

struct MapOptions {
  int size = 320;            // S: maps are size x size pixels
  int bins = 3;              // N orientation bins over [-90, 90) degrees
  bool soft_quality = true;  // ORANGE's soft Q (1 at the centre, 0.9 on the flat part)
  JawChoice jaw = JawChoice::kSmallest;
  double width_scale = 150.0;  // map pixels; width target = clip(opening, 0, scale) / scale
  double shrink = 1.0 / 3.0;   // fraction of the opening drawn (the "shrunken box")
  // Reference-code quirks, off by default (docs/ARCHITECTURE.md says why):
  bool compat_zero_angle_is_empty = false;  // ORANGE: a stored angle of exactly 0 is overwritten
  // GG-CNN: corners truncated to integers first, and its own maps drawn around the centre cast
  // to int
  bool compat_truncate_corners = false;
};

// Bin b = floor(N * (angle + pi/2) / pi) of a wrapped angle, clamped to [0, N-1]. Each bin is
// half-open [lo, hi); an angle within 1e-9 degrees of an edge counts as on it, so rounding of
// a corner-derived angle cannot move a grasp at exactly +-30 degrees (N = 3) across the edge.
int angleBin(double angle, int bins);

// ORANGE's maps: per bin b, quality Q_b, cos 2phi, sin 2phi, normalised width W_b and the
// occupancy O_b; one graspability map for all bins. Background: cos = 1, everything else 0.
// The same layout holds a network's outputs (with sigmoid already applied to O and Graspability).
struct OrangeMaps {
  std::vector<cv::Mat> quality, cos2, sin2, width, occupancy;
  cv::Mat graspability;
  int bins() const { return static_cast<int>(quality.size()); }
};

// GG-CNN's maps: binary quality, cos 2phi, sin 2phi and normalised width; later rectangles
// overwrite earlier ones.
struct GgcnnMaps {
  cv::Mat quality, cos2, sin2, width;
};

// Builds maps from rectangles given in map pixels (see ImageView). Keeps its scratch buffers
// between calls, so one builder per thread makes building allocation-free after the first image.
class MapBuilder {
 public:
  explicit MapBuilder(MapOptions options);

  const MapOptions& options() const { return options_; }

  void buildOrange(const std::vector<GraspRect>& rects, OrangeMaps& maps);
  void buildGgcnn(const std::vector<GraspRect>& rects, GgcnnMaps& maps);

  // The rectangles buildOrange draws: one per shared grasp, with the chosen jaw. Order is the
  // input order of each grasp's first line.
  std::vector<GraspRect> uniqueGrasps(const std::vector<GraspRect>& rects) const;

 private:
  // Pixels of the shrunken box of `g`, clipped to the map; returns the unclipped pixel bounds
  // (row0, row1, col0, col1) through the out parameters for the soft quality.
  void shrunkenBox(const GraspRect& g, int& row0, int& row1, int& col0, int& col1);

  MapOptions options_;
  std::vector<Span> spans_;
};

}  // namespace orangesim::grasp
