// grasp: pictures of grasp maps for people — per-bin final quality over the depth image with
// the decoded grasps drawn (the paper's figure of intermediate maps).
#pragma once

#include <opencv2/core.hpp>

#include "grasp/decode.h"
#include "grasp/maps.h"

namespace orangesim::grasp {

// Depth (metres, any size matching the maps) as an 8-bit BGR grey image, near = bright;
// zero or non-finite pixels are black.
cv::Mat depthToBgr(const cv::Mat& depth);

// Draws a grasp: opening edges (the jaws) thick in `color`, the rest thin.
void drawGrasp(cv::Mat& bgr, const GraspRect& g, const cv::Scalar& color);

// One panel per bin: Q*Graspability*O as a heat overlay on `depth_bgr`, that bin's best grasp
// drawn, and the overall best highlighted. Panels side by side, labelled by angle range.
cv::Mat orangePanels(const cv::Mat& depth_bgr, const OrangeMaps& maps, const OrangeDecoding& d);

// The paper's figure of intermediate maps: a row per stage (Q alone, Q*Gamma, Q*Gamma*O) and a
// column per bin, each over `depth_bgr`, with each bin's best grasp on the last row.
cv::Mat orangeStages(const cv::Mat& depth_bgr, const OrangeMaps& maps, const OrangeDecoding& d);

// GG-CNN's filtered quality over the depth with its decoded grasp (if any).
cv::Mat ggcnnPanel(const cv::Mat& depth_bgr, const cv::Mat& filtered_quality,
                   const std::optional<DecodedGrasp>& d);

}  // namespace orangesim::grasp
