#include "experiment/render_scene.h"

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/config.h"
#include "core/error.h"
#include "scenario/hold_file.h"
#include "scenario/readers.h"
#include "scene/free_effector.h"
#include "scene/robot_model.h"
#include "scene/robot_view.h"
#include "sim/joint_controller.h"
#include "sim/scene.h"

namespace orangesim::experiment {

namespace fs = std::filesystem;

CameraChoice parseCameraChoice(const std::string& name) {
  if (name == "head") return CameraChoice::kHead;
  if (name == "top") return CameraChoice::kTop;
  if (name == "free") return CameraChoice::kFree;
  throw Error("unknown camera '" + name + "' (use head, top or free)");
}

namespace {

void writeImage(const std::string& path, const cv::Mat& image) {
  if (!cv::imwrite(path, image)) throw Error(path + ": cannot write the image");
}

// A colour per id, the same in every image: golden-angle hues, id 0 black.
cv::Vec3b idColour(std::uint32_t id) {
  if (id == 0) return {0, 0, 0};
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(int(id * 137.508) % 180, 200, 230));
  cv::Mat bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  return bgr.at<cv::Vec3b>(0, 0);
}

// The world of a scenario file after it settled, and where its object stands.
struct SettledScene {
  std::unique_ptr<sim::World> world;
  Eigen::Vector3d object_on_table;  // the object's position, at the table top's height
  bool has_robot = false;
  scenario::SceneCamera camera;
};

SettledScene settle(const std::string& path, const std::string& root) {
  const Config c = Config::load(path);
  if (scenario::isRobotViewScenario(c)) {
    const scene::RobotViewScenario sc = scenario::parseRobotViewScenario(c, root);
    return {scene::buildRobotView(sc, scene::RobotModel(root), root),
            {sc.object_position.x(), sc.object_position.y(), sc.table_height},
            true,
            scenario::readSceneCamera(c.section("camera"))};
  }
  if (scenario::isRobotHoldScenario(c))
    throw Error(path +
                ": render takes robot_view scenarios (experiments/render/) and the free "
                "end effectors' hold scenarios, not the robot hold");
  const trial::HoldScenario sc = scenario::parseHoldScenario(c, root);
  const sim::SceneModel scene(trial::holdScene(sc, root));
  SettledScene out{scene.build(), sc.object_pose.translation(), false,
                   scenario::readSceneCamera(c.section("camera"))};
  out.object_on_table.z() = sc.table_height;
  // The mount's motors hold the end effector at its pre-grasp pose while the object settles.
  sim::JointPositionController mount(*out.world, out.world->body("effector"),
                                     scene::mountJointNames());
  out.world->stepFor(0.5);
  return out;
}

}  // namespace

SceneView renderScenario(const std::string& path, const std::string& root, CameraChoice choice,
                         std::optional<std::uint64_t> noise_seed,
                         render::Segmentation segmentation) {
  const SettledScene scene = settle(path, root);
  const render::CameraIntrinsics& k = scene.camera.intrinsics;
  Pose optical;
  switch (choice) {
    case CameraChoice::kHead:
      if (!scene.has_robot)
        throw Error(path + ": no robot in this scenario, so no head camera (use --camera top)");
      optical = scene.world->body(orangesim::scene::robot::kBody)
                    .linkPose(orangesim::scene::robot::kCameraLink);
      break;
    case CameraChoice::kTop:
      // Straight down: rows run towards the robot (world -x), columns towards world -y.
      optical =
          render::lookAt(scene.object_on_table + Eigen::Vector3d(0, 0, 1.0), scene.object_on_table);
      break;
    case CameraChoice::kFree:
      if (!scene.camera.position)
        throw Error(path +
                    ": --camera free needs camera: {position: [x, y, z], look_at: [x, y, "
                    "z]} in the scenario");
      optical = render::lookAt(*scene.camera.position, *scene.camera.look_at);
      break;
  }
  render::DepthCamera camera(k);
  SceneView view{
      camera.capture(*scene.world, optical, segmentation), render::Camera(k, optical), {}};
  if (noise_seed)
    view.stereo_depth = render::noisyDepth(view.frame.depth, k, render::DepthNoise{}, *noise_seed);
  return view;
}

void writeSceneView(const SceneView& v, const std::string& dir, int preview_width) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error(dir + ": cannot create the folder: " + ec.message());
  const render::Frame& f = v.frame;
  const cv::Mat depth(f.height, f.width, CV_32F, const_cast<float*>(f.depth.data()));
  writeImage(dir + "/depth.tiff", depth);
  if (!v.stereo_depth.empty()) {
    const cv::Mat stereo(f.height, f.width, CV_32F, const_cast<float*>(v.stereo_depth.data()));
    writeImage(dir + "/depth_stereo.tiff", stereo);
  }
  // Depth for people: near red, far blue, over the range of what is in view; black = nothing.
  double lo = 0, hi = 0;
  cv::minMaxLoc(depth, nullptr, &hi);
  cv::Mat valid = depth > 0;
  cv::minMaxLoc(depth, &lo, nullptr, nullptr, nullptr, valid);
  cv::Mat scaled;
  depth.convertTo(scaled, CV_8U, hi > lo ? -255.0 / (hi - lo) : 0,
                  hi > lo ? 255.0 * hi / (hi - lo) : 0);
  cv::Mat coloured;
  cv::applyColorMap(scaled, coloured, cv::COLORMAP_JET);
  coloured.setTo(cv::Scalar(0, 0, 0), ~valid);
  writeImage(dir + "/depth.png", coloured);
  cv::Mat rgb(f.height, f.width, CV_8UC3, const_cast<std::uint8_t*>(f.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  writeImage(dir + "/rgb.png", bgr);
  if (preview_width > 0) {
    const cv::Size size(preview_width, preview_width * f.height / f.width);
    cv::Mat small_rgb, small_depth, both;
    cv::resize(bgr, small_rgb, size, 0, 0, cv::INTER_AREA);
    cv::resize(coloured, small_depth, size, 0, 0, cv::INTER_AREA);
    cv::hconcat(small_rgb, small_depth, both);
    writeImage(dir + "/preview.png", both);
  }
  std::vector<cv::Vec3b> palette;
  for (std::uint32_t id = 0; id < f.id_names.size(); ++id) palette.push_back(idColour(id));
  cv::Mat seg(f.height, f.width, CV_8UC3);
  for (int r = 0; r < f.height; ++r) {
    for (int col = 0; col < f.width; ++col) seg.at<cv::Vec3b>(r, col) = palette.at(f.idAt(col, r));
  }
  writeImage(dir + "/seg.png", seg);
  const render::CameraIntrinsics& k = v.camera.intrinsics();
  nlohmann::json j;
  j["intrinsics"] = {{"width", k.width}, {"height", k.height}, {"fx", k.fx},
                     {"fy", k.fy},       {"cx", k.cx},         {"cy", k.cy},
                     {"near_m", k.near}, {"far_m", k.far}};
  const Eigen::Matrix4d m = v.camera.worldFromOptical().matrix();
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({m(r, 0), m(r, 1), m(r, 2), m(r, 3)});
  j["world_from_optical"] = rows;
  j["optical_frame"] = "z forward, x right, y down; pixel (u, v) = (column + 0.5, row + 0.5)";
  j["segmentation"] = f.id_names;
  std::ofstream out(dir + "/camera.json");
  out << j.dump(2) << "\n";
  if (!out) throw Error(dir + "/camera.json: cannot write");
}

}  // namespace orangesim::experiment
