// experiment: a scenario's world seen by a camera, written as files: depth.tiff (float32 metres,
// 0 = nothing), depth.png (colour map for people), rgb.png, seg.png (one colour per id) and
// camera.json (intrinsics, the optical frame's pose in the world, what each id is).
#pragma once

#include <string>

#include "render/camera.h"
#include "render/depth_camera.h"

namespace orangesim::experiment {

enum class CameraChoice {
  kHead,  // the robot's head camera (its optical frame link)
  kTop,   // looking straight down at the object from 1 m above the table top
};
CameraChoice parseCameraChoice(const std::string& name);  // "head" or "top"; else Error

struct SceneView {
  render::Frame frame;
  render::Camera camera;
};

// Builds and settles the world of a scenario file (effector: robot_view) and renders it.
SceneView renderScenario(const std::string& scenario_path, const std::string& project_root,
                         CameraChoice choice);

// Writes the five files into `dir` (created if missing); throws Error naming a file it cannot
// write. A positive `preview_width` also writes preview.png: RGB and the depth colour map side
// by side, each that many pixels wide (for docs).
void writeSceneView(const SceneView& view, const std::string& dir, int preview_width = 0);

}  // namespace orangesim::experiment
