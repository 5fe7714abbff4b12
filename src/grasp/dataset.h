// grasp: a grasp dataset on disk in Jacquard's layout (<object>/<i>_<object>_grasps.txt and
// siblings) or Cornell's (pcdXXXXcpos.txt and siblings): finding its images and loading them.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "grasp/rectangle.h"

namespace orangesim::grasp {

enum class DatasetFormat { kJacquard, kCornell };

// "jacquard" / "cornell"; parseDatasetFormat throws Error on anything else.
std::string toString(DatasetFormat format);
DatasetFormat parseDatasetFormat(const std::string& name);

// Which of a Jacquard image's depths to read: the renderer's perfect one (_perfect_depth.tiff) or
// the sensor's (_stereo_depth.tiff: Jacquard's stereo reconstruction, or orangesim's
// structured-light model of render/depth_noise.h). Cornell has one depth, the sensor's own.
enum class DepthSource { kPerfect, kStereo };
std::string toString(DepthSource source);               // "perfect" / "stereo"
DepthSource parseDepthSource(const std::string& name);  // throws Error on anything else

// The files of one image. Paths that the dataset does not have are empty.
struct Sample {
  std::string name;    // file stem: "3_1a2b3c" (Jacquard), "pcd0101" (Cornell)
  std::string object;  // the object folder (Jacquard) or "" (Cornell)
  std::string grasps;  // annotation file
  std::string depth;   // _perfect_depth.tiff / pcdXXXX.txt
  std::string stereo_depth;
  std::string rgb;
  std::string mask;
};

class Dataset {
 public:
  // Walks `root` recursively; the format is detected from the file names unless given.
  // Throws Error when the folder is missing or holds no annotation file of the format.
  static Dataset open(const std::string& root);
  static Dataset open(const std::string& root, DatasetFormat format);

  const std::string& root() const { return root_; }
  DatasetFormat format() const { return format_; }
  const std::vector<Sample>& samples() const { return samples_; }
  std::size_t size() const { return samples_.size(); }

  // Index of the sample named `name`, or -1.
  int find(const std::string& name) const;

  // The annotated rectangles of sample i in image pixels (all jaw sizes). Cornell rectangles
  // with NaN corners are skipped and counted in `skipped` when given.
  std::vector<GraspRect> grasps(std::size_t i, int* skipped = nullptr) const;
  // Depth in metres, from the source useDepth chose (the perfect depth unless told); Cornell
  // point clouds are inpainted as the reference pipelines do.
  cv::Mat depth(std::size_t i) const;
  // The file depth(i) reads (for messages about that image).
  const std::string& depthFile(std::size_t i) const;
  // Reads `source` from now on. Throws Error for the stereo depth of a Cornell set, or naming the
  // first image that has no such file.
  Dataset& useDepth(DepthSource source);
  DepthSource depthSource() const { return depth_source_; }
  // The image size (width x height) without decoding the depth where the header allows.
  cv::Size imageSize(std::size_t i) const;
  // The camera's horizontal focal length (pixels) for sample i: from the scene file beside it
  // (<stem>_scene.json, camera.intrinsics.fx: a set made by `orangesim dataset generate`), else
  // from DIR/camera.json ({"fx": ...}) for a whole set; 0 when neither says. Throws Error for one
  // that is unreadable or holds no positive fx.
  double focalLength(std::size_t i) const;

 private:
  std::string root_;
  DatasetFormat format_ = DatasetFormat::kJacquard;
  DepthSource depth_source_ = DepthSource::kPerfect;
  std::vector<Sample> samples_;
  std::map<std::string, int> by_name_;
};

}  // namespace orangesim::grasp
