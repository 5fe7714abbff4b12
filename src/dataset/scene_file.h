// dataset: the scene file of a generated image (<view>_<object>_scene.json): the object, its
// settled pose, the camera, the trial and placement settings the annotation used, so that the
// simulated grasp test rebuilds the very world the annotation's trials ran in. JSON in and out.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "core/pose.h"
#include "dataset/annotation_trial.h"
#include "dataset/candidates.h"
#include "render/camera.h"

namespace orangesim::dataset {

// The scene file of a generated image, read back: what the simulated grasp test rebuilds.
struct SceneFile {
  TrialScene scene;  // object_urdf made absolute
  std::string object, family;
  Pose camera_pose = Pose::Identity();  // optical frame, world
  render::CameraIntrinsics intrinsics;
  GraspTrialSettings trial;
  CandidateOptions candidates;  // the placement and the margin; the sampling counts are not kept
};
// Throws Error naming the file for one that is missing or malformed.
SceneFile readSceneFile(const std::string& path);
// The scene file beside an image's grasps file: <stem>_grasps.txt -> <stem>_scene.json.
std::string sceneFileOf(const std::string& grasps_file);
// A scene file's JSON read back; `dir` is the folder its object's URDF is named relative to.
SceneFile sceneFromJson(const nlohmann::json& j, const std::string& dir);

// The pieces of a scene file. Poses: {translation [3], rotation [9], row-major}.
nlohmann::json poseJson(const Pose& p);
Pose poseFromJson(const nlohmann::json& j);  // throws Error for wrong sizes
nlohmann::json trialJson(const GraspTrialSettings& t);
GraspTrialSettings trialFromJson(const nlohmann::json& j);
nlohmann::json intrinsicsJson(const render::CameraIntrinsics& k);
// The table section: center [2], size [2], yaw, height (a scene file without one has the plane).
nlohmann::json tableJson(const TableTop& t);
TableTop tableFromJson(const nlohmann::json& j);  // throws Error for wrong sizes or values
// The candidate section: descent, pad_reach, plane_clearance, margin, max_opening.
nlohmann::json candidateJson(const CandidateOptions& c);

}  // namespace orangesim::dataset
