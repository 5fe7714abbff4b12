// grasp: from maps back to grasps — ORANGE's argmax of Q * Graspability * O (overall and per
// bin) and GG-CNN's Gaussian filter and peak search (ORANGE.md "Inference"). Works on ground-
// truth maps and on network outputs alike; results are in map pixels.
#pragma once

#include <optional>
#include <vector>

#include "grasp/maps.h"

namespace orangesim::grasp {

struct DecodedGrasp {
  GraspRect rect;    // map pixels; jaw = opening / 2, the evaluation convention
  double score = 0;  // final quality at the chosen pixel
  int bin = -1;      // orientation bin (ORANGE), -1 for GG-CNN
};

struct OrangeDecoding {
  DecodedGrasp best;                  // argmax over (bin, row, col)
  std::vector<DecodedGrasp> per_bin;  // argmax over (row, col) of each bin
  // Each bin's next local maxima after its argmax (PeakOptions::per_bin), bin by bin, highest
  // first within a bin: more grasps of each orientation for an arm that cannot reach the best one
  // (not in the paper).
  std::vector<DecodedGrasp> runners_up;
};

// ORANGE's decoding takes the raw argmax (the paper). `sigma` > 0 applies GG-CNN's filter to
// each bin instead (not in the paper): q_b blurred by sigma before the argmax, cos and sin read
// blurred by sigma at the chosen pixel and W by sigma / 2 (GG-CNN's 2, 2 and 1 at sigma = 2).
// It picks the centre of a consistent region over a lone high pixel; on the shipped model's
// validation split it did not help (docs/RESULTS.md, "The default model").
// Which grasps each bin offers beyond the paper's one: its local maxima of q_b, the argmax first,
// each more than `distance` pixels (Chebyshev) from the bin's others, none within `border` pixels
// of the maps' edge (a network's maps peak along a crop's edge, where the depth it was shown is
// cut off). The defaults are the paper's: one grasp a bin, the argmax over every pixel.
struct PeakOptions {
  int per_bin = 1;
  int distance = 10;
  int border = 0;
};

struct OrangeDecodeOptions {
  double width_scale = 150.0;
  double sigma = 0;  // pixels; 0: the paper's raw argmax
  PeakOptions peaks;
};

// Final quality q_b = Q_b * Graspability * O_b; the first maximum in (bin, row, col) order wins
// ties. Angle = atan2(sin, cos) / 2 and opening = width_scale * W at the chosen pixel.
OrangeDecoding decodeOrange(const OrangeMaps& maps, const OrangeDecodeOptions& options);
inline OrangeDecoding decodeOrange(const OrangeMaps& maps, double width_scale = 150.0) {
  OrangeDecodeOptions options;
  options.width_scale = width_scale;
  return decodeOrange(maps, options);
}

// q_b for one bin (for pictures).
cv::Mat finalQuality(const OrangeMaps& maps, int bin);

struct GgcnnDecodeOptions {
  double quality_sigma = 2.0;  // pixels; 0 turns a filter off
  double angle_sigma = 2.0;
  double width_sigma = 1.0;
  int min_distance = 20;   // pixels between peaks
  double threshold = 0.2;  // a peak must exceed this filtered quality
  double width_scale = 150.0;
  // Reference quirks, off by default: blur the raw angle instead of cos and sin (wrong across
  // +-90 degrees), and ignore peaks within min_distance of the border.
  bool compat_blur_raw_angle = false;
  bool compat_exclude_border = false;
  // And among equal maxima (the blurred quality's plateaus) take the one skimage's
  // peak_local_max puts first: np.argsort's tie order, not the first in row order.
  bool compat_numpy_peak_ties = false;
};

// The GG-CNN post-processing: filtered quality, its highest peak above the threshold, angle and
// width filtered at that pixel. Empty when no pixel passes the threshold.
std::optional<DecodedGrasp> decodeGgcnn(const GgcnnMaps& maps, const GgcnnDecodeOptions& options);

// How findPeaks orders peaks of equal value: row by row, or as numpy's argsort leaves them
// (GG-CNN's peak_local_max; grasp/numpy_order.h).
enum class PeakTies { kRowOrder, kNumpyArgsort };

// Up to `count` local maxima of `image` above `threshold`, highest first, at least
// `min_distance` apart (Chebyshev); `border` pixels at each edge are skipped.
std::vector<cv::Point> findPeaks(const cv::Mat& image, int min_distance, double threshold,
                                 int count, int border = 0, PeakTies ties = PeakTies::kRowOrder);

// The value at (row, col) of `image` blurred by a Gaussian of `sigma` (radius 4 sigma, edges
// replicated) — the same number a full blur would put there, for one pixel's cost.
double gaussianAt(const cv::Mat& image, int row, int col, double sigma);

// The full blur with the same kernel and edge rule as gaussianAt.
cv::Mat gaussianBlur(const cv::Mat& image, double sigma);

// The blur as GG-CNN's post-processing computes it (skimage.filters.gaussian on a float32 map:
// scipy's correlate1d down the columns, then along the rows, each in double with the kernel
// folded about its centre, the result rounded to float32 between the passes, edges repeated).
// Slower than gaussianBlur, and equal to the reference to the bit, which makes a plateau of the
// quality map exactly flat as it is there (OpenCV's vectorised sums differ in the last bits
// from column to column).
cv::Mat gaussianBlurAsScipy(const cv::Mat& image, double sigma);

}  // namespace orangesim::grasp
