#include "dataset/scene_file.h"

#include <filesystem>
#include <fstream>
#include <optional>
#include <vector>

#include "core/error.h"

namespace orangesim::dataset {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The trial settings a scene file records (what the SGT replays with).
struct TrialField {
  const char* name;
  double GraspTrialSettings::*member;
};
const TrialField kTrialFields[] = {
    {"pregrasp", &GraspTrialSettings::pregrasp},
    {"approach_speed", &GraspTrialSettings::approach_speed},
    {"close_time", &GraspTrialSettings::close_time},
    {"lift", &GraspTrialSettings::lift},
    {"carry", &GraspTrialSettings::carry},
    {"speed", &GraspTrialSettings::speed},
    {"release_time", &GraspTrialSettings::release_time},
    {"place_tolerance", &GraspTrialSettings::place_tolerance},
    {"min_lift", &GraspTrialSettings::min_lift},
};

}  // namespace

json poseJson(const Pose& p) {
  json rotation = json::array();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) rotation.push_back(p.rotation()(r, c));
  const Eigen::Vector3d t = p.translation();
  return {{"translation", {t.x(), t.y(), t.z()}}, {"rotation", rotation}};
}

Pose poseFromJson(const json& j) {
  Pose p = Pose::Identity();
  const auto t = j.at("translation").get<std::vector<double>>();
  const auto r = j.at("rotation").get<std::vector<double>>();
  if (t.size() != 3 || r.size() != 9)
    throw Error("a pose needs 3 translation and 9 rotation numbers");
  Eigen::Matrix3d m;
  for (int i = 0; i < 9; ++i) m(i / 3, i % 3) = r[std::size_t(i)];
  p.linear() = m;
  p.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
  return p;
}

json trialJson(const GraspTrialSettings& t) {
  json j = {{"time_step", t.physics.time_step}, {"solver_iterations", t.physics.solver_iterations}};
  for (const TrialField& f : kTrialFields) j[f.name] = t.*f.member;
  return j;
}

GraspTrialSettings trialFromJson(const json& j) {
  GraspTrialSettings t;
  for (const TrialField& f : kTrialFields) t.*f.member = j.at(f.name).get<double>();
  t.physics.time_step = j.at("time_step");
  t.physics.solver_iterations = j.at("solver_iterations");
  return t;
}

json intrinsicsJson(const render::CameraIntrinsics& k) {
  return {{"width", k.width}, {"height", k.height}, {"fx", k.fx},     {"fy", k.fy},
          {"cx", k.cx},       {"cy", k.cy},         {"near", k.near}, {"far", k.far}};
}

json tableJson(const TableTop& t) {
  return {{"center", {t.center.x(), t.center.y()}},
          {"size", {t.size.x(), t.size.y()}},
          {"yaw", t.yaw},
          {"height", t.height}};
}

TableTop tableFromJson(const json& j) {
  const auto pair = [&](const char* key) {
    const std::vector<double> v = j.at(key).get<std::vector<double>>();
    if (v.size() != 2) throw Error(std::string("table.") + key + ": needs 2 numbers");
    return Eigen::Vector2d(v[0], v[1]);
  };
  TableTop t;
  t.center = pair("center");
  t.size = pair("size");
  t.yaw = j.at("yaw");
  t.height = j.at("height");
  if (!(t.size.minCoeff() > 0) || !(t.height > 0))
    throw Error("table: its size and height must be positive");
  return t;
}

json candidateJson(const CandidateOptions& c) {
  json j = {{"descent", c.placement.descent},
            {"pad_reach", c.placement.pad_reach},
            {"plane_clearance", c.placement.plane_clearance},
            {"margin", c.margin},
            {"max_opening", c.placement.max_opening}};
  // Written when not Jacquard's optical axis: older scene files, without it, mean that.
  if (c.approach != trial::ApproachAxis::kOpticalAxis) j["approach"] = toString(c.approach);
  if (c.centres == CentreSampling::kGraspable) j["centres"] = "graspable";
  return j;
}

SceneFile sceneFromJson(const json& j, const std::string& dir) {
  SceneFile s;
  s.object = j.at("object").at("name");
  s.family = j.at("object").at("family");
  s.scene.object_urdf = (fs::path(dir) / j.at("object").at("urdf").get<std::string>()).string();
  s.scene.object_pose = poseFromJson(j.at("object_pose"));
  s.scene.plane_friction = j.at("plane_friction");
  if (j.contains("table")) s.scene.table = tableFromJson(j.at("table"));
  s.camera_pose = poseFromJson(j.at("camera").at("pose"));
  const json& k = j.at("camera").at("intrinsics");
  s.intrinsics.width = k.at("width");
  s.intrinsics.height = k.at("height");
  s.intrinsics.fx = k.at("fx");
  s.intrinsics.fy = k.at("fy");
  s.intrinsics.cx = k.at("cx");
  s.intrinsics.cy = k.at("cy");
  s.intrinsics.near = k.at("near");
  s.intrinsics.far = k.at("far");
  s.trial = trialFromJson(j.at("trial"));
  const json& c = j.at("candidate");
  s.candidates.placement.descent = c.at("descent");
  s.candidates.placement.pad_reach = c.at("pad_reach");
  s.candidates.placement.plane_clearance = c.at("plane_clearance");
  s.candidates.margin = c.at("margin");
  s.candidates.placement.max_opening = c.at("max_opening");
  if (c.contains("approach")) {
    const std::string name = c.at("approach");
    const std::optional<trial::ApproachAxis> a = trial::approachAxisNamed(name);
    if (!a) throw Error("candidate.approach: '" + name + "' is not an approach");
    s.candidates.approach = *a;
  }
  return s;
}

std::string sceneFileOf(const std::string& grasps_file) {
  const std::string suffix = "_grasps.txt";
  if (grasps_file.size() < suffix.size() ||
      grasps_file.compare(grasps_file.size() - suffix.size(), suffix.size(), suffix) != 0)
    throw Error(grasps_file + ": not a Jacquard grasps file (*_grasps.txt)");
  return grasps_file.substr(0, grasps_file.size() - suffix.size()) + "_scene.json";
}

SceneFile readSceneFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot read the scene file");
  try {
    return sceneFromJson(json::parse(in), fs::path(path).parent_path().string());
  } catch (const json::exception& e) {
    throw Error(path + ": not a scene file (" + e.what() + ")");
  } catch (const Error& e) {
    throw Error(path + ": " + e.what());
  }
}

}  // namespace orangesim::dataset
