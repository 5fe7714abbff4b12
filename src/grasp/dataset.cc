#include "grasp/dataset.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "grasp/cornell.h"
#include "grasp/image_io.h"
#include "grasp/jacquard.h"

namespace orangesim::grasp {
namespace fs = std::filesystem;
namespace {

const std::string kJacquardSuffix = "_grasps.txt";
const std::regex kCornellGrasps(R"(pcd(\d{4})cpos\.txt)");

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string ifExists(const fs::path& p) { return fs::exists(p) ? p.string() : std::string(); }

std::vector<fs::path> annotationFiles(const std::string& root, DatasetFormat format) {
  std::vector<fs::path> files;
  for (const auto& entry :
       fs::recursive_directory_iterator(root, fs::directory_options::follow_directory_symlink)) {
    if (!entry.is_regular_file()) continue;
    const std::string name = entry.path().filename().string();
    const bool match = format == DatasetFormat::kJacquard ? endsWith(name, kJacquardSuffix)
                                                          : std::regex_match(name, kCornellGrasps);
    if (match) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

Sample jacquardSample(const fs::path& grasps) {
  const std::string file = grasps.filename().string();
  const fs::path dir = grasps.parent_path();
  Sample s;
  s.name = file.substr(0, file.size() - kJacquardSuffix.size());
  s.object = dir.filename().string();
  s.grasps = grasps.string();
  s.depth = ifExists(dir / (s.name + "_perfect_depth.tiff"));
  s.stereo_depth = ifExists(dir / (s.name + "_stereo_depth.tiff"));
  s.rgb = ifExists(dir / (s.name + "_RGB.png"));
  s.mask = ifExists(dir / (s.name + "_mask.png"));
  return s;
}

Sample cornellSample(const fs::path& grasps) {
  const std::string file = grasps.filename().string();
  const fs::path dir = grasps.parent_path();
  Sample s;
  s.name = file.substr(0, 7);  // "pcdXXXX"
  s.grasps = grasps.string();
  s.depth = ifExists(dir / (s.name + ".txt"));
  s.rgb = ifExists(dir / (s.name + "r.png"));
  return s;
}

}  // namespace

std::string toString(DatasetFormat format) {
  return format == DatasetFormat::kJacquard ? "jacquard" : "cornell";
}

DatasetFormat parseDatasetFormat(const std::string& name) {
  if (name == "jacquard") return DatasetFormat::kJacquard;
  if (name == "cornell") return DatasetFormat::kCornell;
  throw Error("unknown dataset format '" + name + "' (use jacquard or cornell)");
}

std::string toString(DepthSource source) {
  return source == DepthSource::kStereo ? "stereo" : "perfect";
}

DepthSource parseDepthSource(const std::string& name) {
  if (name == "perfect") return DepthSource::kPerfect;
  if (name == "stereo") return DepthSource::kStereo;
  throw Error("unknown depth '" + name + "' (use perfect or stereo)");
}

Dataset Dataset::open(const std::string& root) {
  if (!fs::is_directory(root)) throw Error("dataset folder " + root + " does not exist");
  for (DatasetFormat f : {DatasetFormat::kJacquard, DatasetFormat::kCornell}) {
    if (!annotationFiles(root, f).empty()) return open(root, f);
  }
  throw Error("no Jacquard (*_grasps.txt) or Cornell (pcdXXXXcpos.txt) annotations under " + root);
}

Dataset Dataset::open(const std::string& root, DatasetFormat format) {
  if (!fs::is_directory(root)) throw Error("dataset folder " + root + " does not exist");
  Dataset d;
  d.root_ = root;
  d.format_ = format;
  for (const auto& p : annotationFiles(root, format)) {
    d.samples_.push_back(format == DatasetFormat::kJacquard ? jacquardSample(p) : cornellSample(p));
  }
  if (d.samples_.empty()) {
    throw Error("no " + toString(format) + " annotation files under " + root);
  }
  for (std::size_t i = 0; i < d.samples_.size(); ++i) {
    const auto [it, fresh] = d.by_name_.emplace(d.samples_[i].name, static_cast<int>(i));
    if (!fresh) {
      throw Error("two images named " + it->first + " in " + root + ": " +
                  d.samples_[it->second].grasps + " and " + d.samples_[i].grasps);
    }
  }
  return d;
}

int Dataset::find(const std::string& name) const {
  const auto it = by_name_.find(name);
  return it == by_name_.end() ? -1 : it->second;
}

std::vector<GraspRect> Dataset::grasps(std::size_t i, int* skipped) const {
  const Sample& s = samples_.at(i);
  if (format_ == DatasetFormat::kJacquard) return readJacquardGrasps(s.grasps);
  CornellGrasps c = readCornellGrasps(s.grasps);
  if (skipped) *skipped += c.skipped_nan;
  return c.rects;
}

cv::Mat Dataset::depth(std::size_t i) const {
  const Sample& s = samples_.at(i);
  if (s.depth.empty()) throw Error("sample " + s.name + " has no depth image next to " + s.grasps);
  if (format_ == DatasetFormat::kCornell) return inpaintDepth(readCornellPointCloudDepth(s.depth));
  if (depth_source_ != DepthSource::kStereo) return readDepth(s.depth);
  // The grasps were drawn on the perfect depth's pixels: a stereo depth of another size would
  // pair them with other pixels.
  cv::Mat stereo = readDepth(s.stereo_depth);
  const cv::Size perfect = readImageSize(s.depth);
  if (stereo.size() != perfect)
    throw Error(fmt::format("{}: is {}x{}, but its perfect depth {} is {}x{}", s.stereo_depth,
                            stereo.cols, stereo.rows, s.depth, perfect.width, perfect.height));
  return stereo;
}

const std::string& Dataset::depthFile(std::size_t i) const {
  const Sample& s = samples_.at(i);
  return depth_source_ == DepthSource::kStereo ? s.stereo_depth : s.depth;
}

Dataset& Dataset::useDepth(DepthSource source) {
  if (source == DepthSource::kStereo) {
    if (format_ == DatasetFormat::kCornell)
      throw Error(root_ + ": a Cornell set has one depth (its point clouds), no stereo depth");
    for (const Sample& s : samples_)
      if (s.stereo_depth.empty())
        throw Error("the stereo depth was asked for, but " + s.name + " in " + root_ +
                    " has no _stereo_depth.tiff beside " + s.grasps);
  }
  depth_source_ = source;
  return *this;
}

cv::Size Dataset::imageSize(std::size_t i) const {
  const Sample& s = samples_.at(i);
  if (format_ == DatasetFormat::kCornell) return {kCornellCols, kCornellRows};
  for (const std::string* p : {&s.depth, &s.mask, &s.rgb, &s.stereo_depth}) {
    if (!p->empty()) return readImageSize(*p);
  }
  throw Error("sample " + s.name + " has no image next to " + s.grasps + " to take its size from");
}

namespace {

// camera.intrinsics.fx of a scene file, or fx of a camera file.
double focalLengthIn(const std::string& path, bool scene_file) {
  std::ifstream in(path);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
    const nlohmann::json& fx = scene_file ? j.at("camera").at("intrinsics").at("fx") : j.at("fx");
    const double value = fx.get<double>();
    if (value > 0 && std::isfinite(value)) return value;
  } catch (const nlohmann::json::exception&) {
  }
  throw Error(path + ": no positive focal length (" + (scene_file ? "camera.intrinsics.fx" : "fx") +
              ") in it");
}

}  // namespace

double Dataset::focalLength(std::size_t i) const {
  const Sample& s = samples_.at(i);
  const std::string suffix = "_grasps.txt";
  if (s.grasps.size() > suffix.size() &&
      s.grasps.compare(s.grasps.size() - suffix.size(), suffix.size(), suffix) == 0) {
    const std::string scene = s.grasps.substr(0, s.grasps.size() - suffix.size()) + "_scene.json";
    if (std::filesystem::exists(scene)) return focalLengthIn(scene, true);
  }
  const std::string camera = root_ + "/camera.json";
  if (std::filesystem::exists(camera)) return focalLengthIn(camera, false);
  return 0;
}

}  // namespace orangesim::grasp
