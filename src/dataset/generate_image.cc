// dataset: the images of one drop (generateScene, dataset_generation.h): drop the object, render
// its views, draw candidates over the first and execute each, annotate the successes in every
// view, write the images' files.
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
#include "dataset/detail_scene_views.h"
#include "dataset/scene_file.h"
#include "grasp/image_io.h"
#include "grasp/jacquard.h"
#include "render/depth_camera.h"
#include "render/depth_noise.h"

namespace orangesim::dataset {

namespace fs = std::filesystem;
using nlohmann::json;

NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(ImageRecord, index, name, family, candidates, trials, successes,
                                   reused, lines, seconds, trial_seconds)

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
    const auto probe = sim::SceneModel(planeScene({urdf, start, 1.0, {}}, o.trial.physics)).build();
    bottom = probe->body("object").worldBounds().min().z();
  }
  // An upright object is set down (2 mm): a 3 cm fall topples tall, narrow ones.
  start.translation().z() = (upright ? 0.002 : 0.03) - bottom;
  const auto world = sim::SceneModel(planeScene({urdf, start, 1.0, {}}, o.trial.physics)).build();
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

// A table under the object at rest at the origin (DatasetOptions::table). Its near edge faces
// away from world +x, where the trial carries the object, and lies 1 to 15 cm beyond the circle
// around the object's footprint; the far edge and the sides leave room for the 10 cm carry.
TableTop drawTable(const std::string& urdf, const Pose& pose, const DatasetOptions& o, Rng& rng) {
  const auto probe = sim::SceneModel(planeScene({urdf, pose, 1.0, {}}, o.trial.physics)).build();
  const Eigen::AlignedBox3d box = probe->body("object").worldBounds();
  const double radius = 0.5 * box.sizes().head<2>().norm();
  const double yaw = uniform(rng, kPi / 2, 3 * kPi / 2);  // the near edge's outward normal
  const double gap = uniform(rng, 0.01, 0.15);
  const double room = radius + o.trial.carry + 0.03;  // to the far edge and the sides
  TableTop t;
  t.yaw = yaw;
  t.size.x() = std::max(uniform(rng, 0.6, 1.2), radius + gap + room);
  t.size.y() = std::max(uniform(rng, 0.6, 1.4), 2 * room);
  const double side = uniform(rng, -1, 1) * (t.size.y() / 2 - room);
  t.height = uniform(rng, 0.4, 0.9);
  const Eigen::Vector2d normal(std::cos(yaw), std::sin(yaw)), lateral(-normal.y(), normal.x());
  t.center = box.center().head<2>() + normal * (radius + gap - t.size.x() / 2) + lateral * side;
  return t;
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

// The drop's `count` views: the first at a distance, tilt and azimuth drawn around the object's
// centre, the others along its optical axis (detail_scene_views.h).
std::vector<View> renderViews(const DatasetOptions& o, const TrialScene& scene, int count,
                              Rng& rng) {
  const auto world = sim::SceneModel(planeScene(scene, o.trial.physics)).build();
  const Eigen::AlignedBox3d box = world->body("object").worldBounds();
  const Eigen::Vector3d target = box.center();
  const double distance = uniform(rng, o.min_distance, o.max_distance);
  const double tilt = degreesToRadians(uniform(rng, o.min_tilt_deg, o.max_tilt_deg));
  const double azimuth = uniform(rng, 0, 2 * kPi);
  const Eigen::Vector3d position =
      target + distance * Eigen::Vector3d(std::sin(tilt) * std::cos(azimuth),
                                          std::sin(tilt) * std::sin(azimuth), std::cos(tilt));
  const render::CameraIntrinsics k = render::CameraIntrinsics::fromFieldOfView(
      o.image_size, o.image_size, degreesToRadians(o.fov_deg), 0.1, 4.0);
  std::vector<View> views;
  views.push_back({render::Camera(k, render::lookAt(position, target)), {}});
  for (int i = 1; i < count; ++i)
    views.push_back({furtherView(views[0].camera, target, 0.5 * box.diagonal().norm(),
                                 o.min_distance, o.max_distance, rng),
                     {}});
  for (View& v : views) v.frame = cameraFor(k).capture(*world, v.camera.worldFromOptical());
  return views;
}

cv::Mat depthMat(const std::vector<float>& d, int w, int h) {
  return cv::Mat(h, w, CV_32F, const_cast<float*>(d.data())).clone();
}

// One image of a drop, as it is made.
struct SceneImage {
  int index = 0;
  std::string stem;
  SceneFile file;  // the scene as its file gives it back
  cv::Mat perfect, mask;
  ImageRecord record;
  std::vector<grasp::GraspRect> lines;
};

// Writes the view's depths (perfect and the sensor model's), RGB and mask, and keeps the perfect
// depth and the mask in `image`.
void writeViewFiles(const DatasetOptions& o, const View& view, SceneImage& image) {
  const render::Frame& f = view.frame;
  image.perfect = depthMat(f.depth, f.width, f.height);
  image.mask = cv::Mat(f.height, f.width, CV_8U, cv::Scalar(0));
  std::uint32_t object_id = 0;
  for (std::uint32_t id = 0; id < f.id_names.size(); ++id)
    if (f.id_names[id] == "object") object_id = id;
  for (int i = 0; i < f.width * f.height; ++i)
    if (object_id && f.ids[std::size_t(i)] == object_id) image.mask.data[i] = 255;
  grasp::writeDepthTiff(image.stem + "_perfect_depth.tiff", image.perfect);
  const render::DepthPair pair =
      render::jacquardDepthPair(f.depth, view.camera.intrinsics(), render::DepthNoise{},
                                o.seed * 1000003u + streamIndexOf(o, image.index));
  grasp::writeDepthTiff(image.stem + "_stereo_depth.tiff",
                        depthMat(pair.stereo, f.width, f.height));
  cv::Mat rgb(f.height, f.width, CV_8UC3, const_cast<std::uint8_t*>(f.rgb.data())), bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  grasp::writeImage(image.stem + "_RGB.png", bgr);
  grasp::writeImage(image.stem + "_mask.png", image.mask);
}

// A rectangle as its grasps line reads back.
grasp::GraspRect asWritten(const grasp::GraspRect& rect, const std::string& stem) {
  return grasp::parseJacquardLine(grasp::toJacquardLine(rect), stem, 0);
}

// A grasp executed from the first image (its rectangle `rect`, `jaws` the jaw sizes that
// succeeded) carried into every further image where it reads back to about `executed`, and
// written there for each jaw with which the grasp that image places succeeds too.
void annotateFurther(const grasp::GraspRect& rect, const trial::PlacedGrasp& executed,
                     const std::vector<int>& jaws, const GraspTrials& trials,
                     std::vector<SceneImage>& images) {
  const SceneImage& first = images[0];
  const render::Camera from(first.file.intrinsics, first.file.camera_pose);
  const double depth = trial::centreDepth(first.perfect, rect.center.row, rect.center.col);
  for (std::size_t v = 1; v < images.size(); ++v) {
    SceneImage& image = images[v];
    const render::Camera to(image.file.intrinsics, image.file.camera_pose);
    const ViewRect seen = rectInView(rect, depth, from, to);
    if (!(seen.depth > 0)) continue;
    grasp::GraspRect there = seen.rect;
    there.jaw = 0.01 * jaws[0] * to.intrinsics().fx / seen.depth;
    there = asWritten(there, image.stem);
    trial::PlacedGrasp g;
    if (!readsBackTo(there, image.perfect, to, first.file.candidates.placement,
                     first.file.candidates.aim(), executed, &g))
      continue;
    // Executed again as this view places it: every written line was executed and succeeded.
    for (std::size_t j = 0; j < jaws.size(); ++j) {
      const TrialOutcome t = trials.run(g, jaws[j]);
      ++images[0].record.trials;
      if (!t.success) {
        if (j == 0) break;
        continue;
      }
      if (j == 0) {
        ++image.record.successes;
        ++image.record.reused;
      }
      there.jaw = 0.01 * jaws[j] * to.intrinsics().fx / seen.depth;
      image.lines.push_back(asWritten(there, image.stem));
    }
  }
}

json xyz(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// A line of <stem>_candidates.jsonl: the candidate, what a geometric pre-check could know of it
// (docs/RESULTS.md, "A wider opening": nothing that separates the successes) and its first jaw's
// outcome.
std::string candidateLogLine(const Candidate& c, const grasp::GraspRect& rect,
                             const trial::PlacedGrasp& g, const TrialOutcome& t,
                             const GraspTrials& trials, int jaw) {
  const GraspTrials::Reach reach = trials.reach(g, jaw);
  return json{{"angle_rad", rect.angle},
              {"center_px", {rect.center.row, rect.center.col}},
              {"opening_px", rect.opening},
              {"jaw_px", rect.jaw},
              {"opening_m", g.opening},
              {"tcp_m", xyz(g.tcp.translation())},
              {"approach", xyz(g.tcp.linear().col(0))},
              {"closing", xyz(g.tcp.linear().col(1))},
              {"contact_angle_deg", c.contact_angle_deg},
              {"touchable", reach.touchable},
              {"approach_clearance_m", std::isfinite(reach.approach_clearance)
                                           ? json(reach.approach_clearance)
                                           : json(nullptr)},
              {"success", t.success},
              {"reason", t.reason},
              {"detail", t.detail},
              {"steps", t.steps},
              {"solver_iterations", t.solver_iterations}}
             .dump() +
         "\n";
}

// Candidates over the first view, each executed; a success is tried with the other jaws too, and
// annotated in the drop's other views. The lines are every one executed and successful.
void annotate(const DatasetOptions& o, const std::string& root, std::vector<SceneImage>& images,
              Rng& rng) {
  SceneImage& first = images[0];
  const SceneFile& sf = first.file;
  const render::Camera camera(sf.intrinsics, sf.camera_pose);
  CandidateOptions candidate_options = o.candidates;
  candidate_options.placement = sf.candidates.placement;
  candidate_options.margin = sf.candidates.margin;
  candidate_options.approach = sf.candidates.approach;
  const std::vector<Candidate> candidates =
      sampleCandidates(first.perfect, first.mask, camera, candidate_options, rng);
  ImageRecord& r = first.record;
  r.candidates = int(candidates.size());
  const GraspTrials trials(sf.scene, root, sf.trial, o.jaws);
  const auto trial_start = std::chrono::steady_clock::now();
  std::string log;  // <stem>_candidates.jsonl, with log_candidates
  const double fx = camera.intrinsics().fx;
  for (const Candidate& c : candidates) {
    // The gripper pose comes from the rectangle as its grasps line reads back; the jaw does not
    // move the gripper, so one pose serves every jaw size.
    grasp::GraspRect rect = c.rect;
    rect.jaw = 0.01 * o.jaws[0] * fx / c.depth;
    rect = asWritten(rect, first.stem);
    trial::PlacedGrasp g;
    if (!trial::graspFromRect(rect, first.perfect, camera, candidate_options.placement, g,
                              candidate_options.aim()))
      continue;
    std::vector<int> succeeded;
    for (std::size_t j = 0; j < o.jaws.size(); ++j) {
      const TrialOutcome t = trials.run(g, o.jaws[j]);
      ++r.trials;
      if (j == 0 && o.log_candidates) log += candidateLogLine(c, rect, g, t, trials, o.jaws[0]);
      if (!t.success) {
        if (j == 0) break;
        continue;
      }
      if (j == 0) ++r.successes;
      succeeded.push_back(o.jaws[j]);
      rect.jaw = 0.01 * o.jaws[j] * fx / c.depth;
      first.lines.push_back(rect);
    }
    if (!succeeded.empty()) annotateFurther(rect, g, succeeded, trials, images);
  }
  r.trial_seconds = secondsSince(trial_start);
  if (o.log_candidates) writeFileAtomically(candidateLogPath(first.stem), log);
}

// The scene file's JSON of an image: the object, where it settled, and the camera.
json sceneJson(const ObjectFiles& object, const TrialScene& scene, const View& view,
               const DatasetOptions& o) {
  json j = {{"object",
             {{"name", object.name},
              {"family", object.family},
              {"urdf", fs::path(object.urdf).filename().string()}}},
            {"plane_friction", scene.plane_friction},
            {"object_pose", poseJson(scene.object_pose)},
            {"camera",
             {{"pose", poseJson(view.camera.worldFromOptical())},
              {"intrinsics", intrinsicsJson(view.camera.intrinsics())}}},
            {"trial", trialJson(o.trial)},
            {"candidate", candidateJson(o.candidates)}};
  if (scene.table) j["table"] = tableJson(*scene.table);
  return j;
}

}  // namespace

namespace internal {
json imageRecordJson(const ImageRecord& r) { return r; }
ImageRecord imageRecordFromJson(const json& j) { return j.get<ImageRecord>(); }
}  // namespace internal

std::vector<ImageRecord> generateScene(const DatasetOptions& o, const std::string& root,
                                       int index) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<int> indices = sceneImagesOf(o, index);
  const ObjectFiles object = prepareObject(o, root, slotOf(o, index).object);
  Rng rng = streamRng(o.seed, 2 * streamIndexOf(o, index) + 1);
  // The pose as the scene file will give it back (bit for bit), so that a replay from the file
  // builds the very world the annotation's trials ran in.
  TrialScene scene{object.urdf,
                   poseFromJson(json::parse(poseJson(dropObject(object.urdf, o, rng)).dump())),
                   1.0,
                   {}};
  // Drawn only when asked for, so that datasets without tables keep their streams.
  if (o.table > 0 && uniform(rng, 0, 1) < o.table)
    scene.table = tableFromJson(
        json::parse(tableJson(drawTable(object.urdf, scene.object_pose, o, rng)).dump()));
  const std::vector<View> views = renderViews(o, scene, int(indices.size()), rng);
  std::vector<SceneImage> images(indices.size());
  std::vector<json> scene_json(indices.size());
  for (std::size_t v = 0; v < indices.size(); ++v) {
    SceneImage& image = images[v];
    image.index = indices[v];
    image.stem = imageStem(o, image.index, object.name);
    image.record.index = image.index;
    image.record.name = fmt::format("{}_{}", slotOf(o, image.index).view, object.name);
    image.record.family = object.family;
    writeViewFiles(o, views[v], image);
    scene_json[v] = sceneJson(object, scene, views[v], o);
    // Everything below runs on the scene as read back from its file, and each grasp is executed
    // from its rectangle as read back from the grasps file: a replay computes the same numbers.
    image.file =
        sceneFromJson(json::parse(scene_json[v].dump()), fs::path(image.stem).parent_path());
  }
  annotate(o, root, images, rng);
  images[0].record.seconds = secondsSince(start);
  std::vector<ImageRecord> records;
  for (std::size_t v = 0; v < images.size(); ++v) {
    SceneImage& image = images[v];
    image.record.lines = int(image.lines.size());
    json& j = scene_json[v];
    j["jaws_cm"] = o.jaws;
    j["seed"] = o.seed;
    j["index"] = image.index;
    j["statistics"] = imageRecordJson(image.record);
    writeFileAtomically(image.stem + "_scene.json", j.dump(1) + "\n");
    std::string text;
    for (const auto& g : image.lines) text += grasp::toJacquardLine(g) + "\n";
    writeFileAtomically(image.stem + "_grasps.txt", text);
    records.push_back(image.record);
  }
  return records;
}

}  // namespace orangesim::dataset
