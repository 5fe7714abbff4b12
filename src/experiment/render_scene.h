// experiment: a scenario's world seen by a camera, written as files: depth.tiff (float32 metres,
// 0 = nothing), depth.png (colour map for people), rgb.png, seg.png (one colour per id) and
// camera.json (intrinsics, the optical frame's pose in the world, what each id is).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "render/camera.h"
#include "render/depth_camera.h"
#include "render/depth_noise.h"

namespace orangesim::experiment {

enum class CameraChoice {
  kHead,  // the robot's head camera (its optical frame link)
  kTop,   // looking straight down at the object from 1 m above the table top (image rows run
          // towards world -x, columns towards world -y)
  kFree,  // the scenario's camera.position looking at camera.look_at
};
CameraChoice parseCameraChoice(const std::string& name);  // "head", "top" or "free"; else Error

struct SceneView {
  render::Frame frame;
  render::Camera camera;
  std::vector<float> stereo_depth;  // the sensor model's reading (Jacquard's "stereo"), if asked
};

// Builds and settles the world of a scenario file and renders it: a robot_view scenario (head,
// top or free camera) or a free end effector's hold scenario at its pre-grasp pose (top or free
// camera), with the intrinsics of the scenario's camera section. With a `noise_seed`, also the
// sensor model's depth (render::DepthNoise defaults) from that seed.
SceneView renderScenario(const std::string& scenario_path, const std::string& project_root,
                         CameraChoice choice, std::optional<std::uint64_t> noise_seed = {},
                         render::Segmentation segmentation = render::Segmentation::kBody);

// Writes the five files into `dir` (created if missing), and depth_stereo.tiff when the view has
// the sensor model's depth; throws Error naming a file it cannot
// write. A positive `preview_width` also writes preview.png: RGB and the depth colour map side
// by side, each that many pixels wide (for docs).
void writeSceneView(const SceneView& view, const std::string& dir, int preview_width = 0);

}  // namespace orangesim::experiment
