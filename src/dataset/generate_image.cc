// dataset: one generated image (generateImage, dataset_generation.h): drop the object, render
// it, draw candidates over the rendering and execute each, write the image's files.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "core/atomic_file.h"
#include "core/clock.h"
#include "core/units.h"
#include "dataset/dataset_generation.h"
#include "dataset/detail_layout.h"
#include "dataset/scene_file.h"
#include "grasp/image_io.h"
#include "grasp/jacquard.h"
#include "render/depth_camera.h"
#include "render/depth_noise.h"

namespace orangesim::dataset {

namespace fs = std::filesystem;
using nlohmann::json;

NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(ImageRecord, index, name, family, candidates, trials, successes,
                                   lines, seconds, trial_seconds)

namespace {

using namespace internal;

// A rotation drawn uniformly (a normalised 4-D Gaussian is a uniform quaternion).
Eigen::Matrix3d randomRotation(Rng& rng) {
  std::normal_distribution<double> n(0, 1);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized().toRotationMatrix();
}

// Drops the object from a random orientation 3 cm above the plane and lets it come to rest (no
// pose change above 0.5 mm or 0.005 rad over 0.1 s), then moves it over the origin. Throws
// SimulationError on a blow-up.
Pose dropObject(const std::string& urdf, const DatasetOptions& o, Rng& rng) {
  Eigen::Matrix3d rotation = randomRotation(rng);
  // Drawn only when asked for, so that datasets without upright objects keep their streams.
  const bool upright = o.upright > 0 && uniform(rng, 0, 1) < o.upright;
  if (upright)
    rotation = Eigen::AngleAxisd(uniform(rng, -kPi, kPi), Eigen::Vector3d::UnitZ()).matrix();
  Pose start = Pose::Identity();
  start.linear() = rotation;
  double bottom = 0;
  {
    const auto probe = sim::SceneModel(planeScene({urdf, start, 1.0}, o.trial.physics)).build();
    bottom = probe->body("object").worldBounds().min().z();
  }
  // An upright object is set down (2 mm): a 3 cm fall topples tall, narrow ones.
  start.translation().z() = (upright ? 0.002 : 0.03) - bottom;
  const auto world = sim::SceneModel(planeScene({urdf, start, 1.0}, o.trial.physics)).build();
  const sim::Body& object = world->body("object");
  const double dt = world->settings().time_step;
  const int window = std::max(1, int(std::lround(0.1 / dt)));
  Pose last = object.linkPose(-1);
  for (int step = 1; step * dt < o.settle_time; ++step) {
    world->step();
    if (step % window) continue;
    const Pose now = object.linkPose(-1);
    const double moved = (now.translation() - last.translation()).norm();
    const double turned = Eigen::AngleAxisd(now.rotation() * last.rotation().transpose()).angle();
    last = now;
    if (moved < 5e-4 && turned < 5e-3) break;
  }
  const Eigen::AlignedBox3d box = object.worldBounds();
  Pose settled = object.linkPose(-1);
  settled.translation().x() -= box.center().x();
  settled.translation().y() -= box.center().y();
  return settled;
}

render::DepthCamera& cameraFor(const render::CameraIntrinsics& k) {
  // One GL context per process, made on first use (after any fork).
  static std::unique_ptr<render::DepthCamera> camera;
  if (!camera || camera->intrinsics().width != k.width || camera->intrinsics().fx != k.fx) {
    camera = std::make_unique<render::DepthCamera>(k);
    markGlProcess();
  }
  return *camera;
}

struct View {
  render::Camera camera;
  render::Frame frame;
};

View renderView(const DatasetOptions& o, const TrialScene& scene, Rng& rng) {
  const auto world = sim::SceneModel(planeScene(scene, o.trial.physics)).build();
  const Eigen::Vector3d target = world->body("object").worldBounds().center();
  const double distance = uniform(rng, o.min_distance, o.max_distance);
  const double tilt = degreesToRadians(uniform(rng, o.min_tilt_deg, o.max_tilt_deg));
  const double azimuth = uniform(rng, 0, 2 * kPi);
  const Eigen::Vector3d position =
      target + distance * Eigen::Vector3d(std::sin(tilt) * std::cos(azimuth),
                                          std::sin(tilt) * std::sin(azimuth), std::cos(tilt));
  const render::CameraIntrinsics k = render::CameraIntrinsics::fromFieldOfView(
      o.image_size, o.image_size, degreesToRadians(o.fov_deg), 0.1, 4.0);
  View v{render::Camera(k, render::lookAt(position, target)), {}};
  v.frame = cameraFor(k).capture(*world, v.camera.worldFromOptical());
  return v;
}

cv::Mat depthMat(const std::vector<float>& d, int w, int h) {
  return cv::Mat(h, w, CV_32F, const_cast<float*>(d.data())).clone();
}

// Writes the view's depths (perfect and the sensor model's), RGB and mask; returns the perfect
// depth and the mask.
std::pair<cv::Mat, cv::Mat> writeViewFiles(const DatasetOptions& o, int index, const View& view,
                                           const std::string& stem) {
  const render::Frame& f = view.frame;
  const cv::Mat perfect = depthMat(f.depth, f.width, f.height);
  cv::Mat mask(f.height, f.width, CV_8U, cv::Scalar(0));
  std::uint32_t object_id = 0;
  for (std::uint32_t id = 0; id < f.id_names.size(); ++id)
    if (f.id_names[id] == "object") object_id = id;
  for (int i = 0; i < f.width * f.height; ++i)
    if (object_id && f.ids[std::size_t(i)] == object_id) mask.data[i] = 255;
  grasp::writeDepthTiff(stem + "_perfect_depth.tiff", perfect);
  const render::DepthPair pair =
      render::jacquardDepthPair(f.depth, view.camera.intrinsics(), render::DepthNoise{},
                                o.seed * 1000003u + std::uint64_t(index));
  grasp::writeDepthTiff(stem + "_stereo_depth.tiff", depthMat(pair.stereo, f.width, f.height));
  cv::Mat rgb(f.height, f.width, CV_8UC3, const_cast<std::uint8_t*>(f.rgb.data())), bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  grasp::writeImage(stem + "_RGB.png", bgr);
  grasp::writeImage(stem + "_mask.png", mask);
  return {perfect, mask};
}

// Candidates over the view, each executed; a success is tried with the other jaws too. Returns
// the lines of the grasps file (every one executed and successful).
std::vector<grasp::GraspRect> annotate(const DatasetOptions& o, const std::string& root,
                                       const SceneFile& sf, const cv::Mat& perfect,
                                       const cv::Mat& mask, const std::string& stem, Rng& rng,
                                       ImageRecord& r) {
  const render::Camera camera(sf.intrinsics, sf.camera_pose);
  CandidateOptions candidate_options = o.candidates;
  candidate_options.placement = sf.candidates.placement;
  candidate_options.margin = sf.candidates.margin;
  const std::vector<Candidate> candidates =
      sampleCandidates(perfect, mask, camera, candidate_options, rng);
  r.candidates = int(candidates.size());
  const GraspTrials trials(sf.scene, root, sf.trial, o.jaws);
  const auto trial_start = std::chrono::steady_clock::now();
  std::vector<grasp::GraspRect> lines;
  std::string log;  // <stem>_candidates.jsonl, with log_candidates
  const double fx = camera.intrinsics().fx;
  for (const Candidate& c : candidates) {
    // The gripper pose comes from the rectangle as its grasps line reads back; the jaw does not
    // move the gripper, so one pose serves every jaw size.
    grasp::GraspRect rect = c.rect;
    rect.jaw = 0.01 * o.jaws[0] * fx / c.depth;
    rect = grasp::parseJacquardLine(grasp::toJacquardLine(rect), stem, 0);
    trial::PlacedGrasp g;
    if (!trial::graspFromRect(rect, perfect, camera, candidate_options.placement, g)) continue;
    for (std::size_t j = 0; j < o.jaws.size(); ++j) {
      const TrialOutcome t = trials.run(g, o.jaws[j]);
      ++r.trials;
      if (j == 0 && o.log_candidates)
        log += json{{"angle_rad", rect.angle},
                    {"opening_m", g.opening},
                    {"contact_angle_deg", c.contact_angle_deg},
                    {"success", t.success},
                    {"reason", t.reason}}
                   .dump() +
               "\n";
      if (!t.success) {
        if (j == 0) break;
        continue;
      }
      if (j == 0) ++r.successes;
      rect.jaw = 0.01 * o.jaws[j] * fx / c.depth;
      lines.push_back(rect);
    }
  }
  r.trial_seconds = secondsSince(trial_start);
  if (o.log_candidates) writeFileAtomically(stem + "_candidates.jsonl", log);
  return lines;
}

}  // namespace

namespace internal {
json imageRecordJson(const ImageRecord& r) { return r; }
ImageRecord imageRecordFromJson(const json& j) { return j.get<ImageRecord>(); }
}  // namespace internal

ImageRecord generateImage(const DatasetOptions& o, const std::string& root, int index) {
  const auto start = std::chrono::steady_clock::now();
  const ImageSlot slot = slotOf(o, index);
  const ObjectFiles object = prepareObject(o, root, slot.object);
  Rng rng = streamRng(o.seed, 2 * std::uint64_t(index) + 1);
  ImageRecord r;
  r.index = index;
  r.name = fmt::format("{}_{}", slot.view, object.name);
  r.family = object.family;

  // The scene as the scene file will give it back (bit for bit), so that a replay from the file
  // builds the very world the annotation's trials ran in.
  json scene_json = {{"object",
                      {{"name", object.name},
                       {"family", object.family},
                       {"urdf", fs::path(object.urdf).filename().string()}}},
                     {"plane_friction", 1.0},
                     {"object_pose", poseJson(dropObject(object.urdf, o, rng))}};
  TrialScene scene{object.urdf, poseFromJson(json::parse(scene_json["object_pose"].dump())), 1.0};
  const View view = renderView(o, scene, rng);
  const std::string stem = imageStem(o, index, object.name);
  const auto [perfect, mask] = writeViewFiles(o, index, view, stem);
  scene_json["camera"] = {{"pose", poseJson(view.camera.worldFromOptical())},
                          {"intrinsics", intrinsicsJson(view.camera.intrinsics())}};
  scene_json["trial"] = trialJson(o.trial);
  scene_json["candidate"] = candidateJson(o.candidates);
  // Everything below runs on the scene as read back from its file, and each grasp is executed
  // from its rectangle as read back from the grasps file: a replay computes the same numbers.
  const SceneFile sf = sceneFromJson(json::parse(scene_json.dump()), fs::path(stem).parent_path());
  const std::vector<grasp::GraspRect> lines = annotate(o, root, sf, perfect, mask, stem, rng, r);
  r.lines = int(lines.size());
  r.seconds = secondsSince(start);

  scene_json["jaws_cm"] = o.jaws;
  scene_json["seed"] = o.seed;
  scene_json["index"] = index;
  scene_json["statistics"] = imageRecordJson(r);
  writeFileAtomically(stem + "_scene.json", scene_json.dump(1) + "\n");
  std::string text;
  for (const auto& g : lines) text += grasp::toJacquardLine(g) + "\n";
  writeFileAtomically(stem + "_grasps.txt", text);
  return r;
}

}  // namespace orangesim::dataset
