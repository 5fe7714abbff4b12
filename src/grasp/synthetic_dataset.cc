#include "grasp/synthetic_dataset.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>

#include <fmt/format.h>

#include "core/error.h"
#include "core/progress.h"
#include "core/rng.h"
#include "grasp/image_io.h"
#include "grasp/jacquard.h"

namespace orangesim::grasp {
namespace {

using Shape = SynthObject::Shape;

// Symmetric grid -limit .. limit through 0 with spacing `step`.
std::vector<double> grid(double limit, double step) {
  std::vector<double> v;
  if (limit < 0) return v;
  const int k = step > 0 ? static_cast<int>(std::floor(limit / step + 1e-9)) : 0;
  for (int i = -k; i <= k; ++i) v.push_back(i * step);
  return v;
}

// The object's shape and size: the same in every view of one object folder.
SynthObject drawObject(Rng& rng, double px_per_m, const SynthOptions& o) {
  SynthObject s;
  const int kind = uniformInt(rng, 0, 2);
  const double max_contact = o.max_opening - 2 * o.clearance;
  if (kind == 0) {
    s.shape = Shape::kBox;
    s.length = uniform(rng, 0.02, 0.15);
    s.breadth = uniform(rng, 0.02, std::min(0.15, max_contact));  // graspable across its breadth
    s.height = uniform(rng, 0.02, 0.10);
  } else if (kind == 1) {
    s.shape = Shape::kUprightCylinder;
    s.length = s.breadth = uniform(rng, 0.03, std::min(0.08, max_contact));
    s.height = uniform(rng, 0.03, 0.12);
  } else {
    s.shape = Shape::kLyingCylinder;
    s.length = uniform(rng, 0.05, 0.20);
    s.breadth = uniform(rng, 0.02, std::min(0.07, max_contact));
    s.height = s.breadth;
  }
  s.length *= px_per_m;
  s.breadth *= px_per_m;
  return s;
}

// Height above the plane (metres) of object `s` at pixel (r, c), or a negative number outside.
double heightAt(const SynthObject& s, double r, double c, double px_per_m) {
  const double dr = r - s.center.row, dc = c - s.center.col;
  const double u = -dr * std::sin(s.yaw) + dc * std::cos(s.yaw);  // along the yaw axis
  const double v = dr * std::cos(s.yaw) + dc * std::sin(s.yaw);   // across it
  switch (s.shape) {
    case Shape::kBox:
      return (std::abs(u) <= s.length / 2 && std::abs(v) <= s.breadth / 2) ? s.height : -1;
    case Shape::kUprightCylinder:
      return (u * u + v * v <= s.length * s.length / 4) ? s.height : -1;
    case Shape::kLyingCylinder: {
      const double radius = s.breadth / 2;
      if (std::abs(u) > s.length / 2 || std::abs(v) > radius) return -1;
      return (radius + std::sqrt(radius * radius - v * v)) / px_per_m;
    }
  }
  return -1;
}

// Grasps across a pair of parallel faces `contact` apart; centres slide along the faces
// (`face` long) in the direction `slide` (radians), openings tilt up to atan(mu).
void facePairGrasps(const SynthObject& s, double axis, double contact, double face, double px_per_m,
                    const SynthOptions& o, std::vector<GraspRect>& out) {
  const double max_tilt = std::atan(o.friction);
  const double slide = axis + kPi / 2;
  const double step = o.position_step * px_per_m;
  for (double tilt : grid(max_tilt, o.angle_step_deg * kPi / 180)) {
    const double opening = contact / std::cos(tilt) + 2 * o.clearance * px_per_m;
    if (opening > o.max_opening * px_per_m) continue;
    // The jaws' centre line must meet the faces a margin inside their ends; a jaw longer than
    // the face still holds (the pad overhangs), so every jaw size is annotated, as in Jacquard.
    for (double t : grid(face / 2 - o.face_margin * px_per_m, step)) {
      // The slide direction in (row, col) for the angle convention: -sin, cos.
      const ImagePoint c{s.center.row - t * std::sin(slide), s.center.col + t * std::cos(slide)};
      for (double jaw_m : o.jaws)
        out.push_back({c, wrapAngle(axis + tilt), opening, jaw_m * px_per_m});
    }
  }
}

void cylinderGrasps(const SynthObject& s, double px_per_m, const SynthOptions& o,
                    std::vector<GraspRect>& out) {
  const double radius = s.length / 2;
  // An off-centre chord's contact normals stay in the friction cone up to this offset.
  const double max_offset = radius * std::sin(std::atan(o.friction));
  const double step = o.position_step * px_per_m;
  const double angle_step = o.angle_step_deg * kPi / 180;
  for (double a = -kPi / 2; a < kPi / 2 - 1e-9; a += angle_step) {
    for (double t : grid(max_offset, step)) {
      const double opening = 2 * std::sqrt(radius * radius - t * t) + 2 * o.clearance * px_per_m;
      if (opening > o.max_opening * px_per_m) continue;
      const double slide = a + kPi / 2;
      const ImagePoint c{s.center.row - t * std::sin(slide), s.center.col + t * std::cos(slide)};
      for (double jaw_m : o.jaws) out.push_back({c, wrapAngle(a), opening, jaw_m * px_per_m});
    }
  }
}

void objectGrasps(const SynthObject& s, double px_per_m, const SynthOptions& o,
                  std::vector<GraspRect>& out) {
  if (s.shape == Shape::kUprightCylinder) {
    cylinderGrasps(s, px_per_m, o, out);
    return;
  }
  // Across the length (opening along the yaw axis), then across the breadth.
  facePairGrasps(s, s.yaw, s.length, s.breadth, px_per_m, o, out);
  facePairGrasps(s, s.yaw + kPi / 2, s.breadth, s.length, px_per_m, o, out);
}

bool placeObjects(std::vector<SynthObject>& objects, Rng& rng, double size_px, double margin_px) {
  for (std::size_t i = 0; i < objects.size(); ++i) {
    SynthObject& s = objects[i];
    const double reach = 0.5 * std::hypot(s.length, s.breadth) + margin_px;
    bool placed = false;
    for (int attempt = 0; attempt < 200 && !placed; ++attempt) {
      if (2 * reach >= size_px) break;
      s.center = {uniform(rng, reach, size_px - reach), uniform(rng, reach, size_px - reach)};
      s.yaw = uniform(rng, -kPi / 2, kPi / 2);
      placed = true;
      for (std::size_t j = 0; j < i && placed; ++j) {
        const SynthObject& q = objects[j];
        const double other = 0.5 * std::hypot(q.length, q.breadth) + margin_px;
        placed =
            std::hypot(s.center.row - q.center.row, s.center.col - q.center.col) > reach + other;
      }
    }
    if (!placed) {
      objects.resize(i);
      return i > 0;
    }
  }
  return true;
}

}  // namespace

SynthScene synthesizeScene(const SynthOptions& o, int index) {
  if (o.image_size < 32) throw Error("synthetic images must be at least 32 px");
  const double px_per_m = o.image_size / o.scene_width;
  const int object_set = index / std::max(1, o.views_per_object);
  Rng shape_rng = streamRng(o.seed, 2 * std::uint64_t(object_set));
  Rng place_rng = streamRng(o.seed, 2 * std::uint64_t(index) + 1);

  const int count = uniformInt(shape_rng, 1, std::max(1, o.max_objects));
  SynthScene scene;
  for (int i = 0; i < count; ++i) scene.objects.push_back(drawObject(shape_rng, px_per_m, o));
  std::vector<cv::Vec3b> colors;
  for (int i = 0; i < count; ++i) {
    colors.emplace_back(uchar(uniformInt(shape_rng, 40, 230)),
                        uchar(uniformInt(shape_rng, 40, 230)),
                        uchar(uniformInt(shape_rng, 40, 230)));
  }
  // Keep objects a jaw apart so annotated grasps do not reach into a neighbour.
  if (!placeObjects(scene.objects, place_rng, o.image_size, 0.04 * px_per_m)) {
    throw Error("synthetic objects do not fit the image; enlarge --scene-width or the image size");
  }

  const int n = o.image_size;
  scene.depth = cv::Mat(n, n, CV_32F, cv::Scalar(o.camera_height));
  scene.mask = cv::Mat::zeros(n, n, CV_8U);
  scene.rgb = cv::Mat(n, n, CV_8UC3, cv::Scalar(150, 150, 150));
  for (std::size_t k = 0; k < scene.objects.size(); ++k) {
    const SynthObject& s = scene.objects[k];
    const double reach = 0.5 * std::hypot(s.length, s.breadth) + 1;
    const int r0 = std::max(0, int(s.center.row - reach)),
              r1 = std::min(n - 1, int(s.center.row + reach));
    const int c0 = std::max(0, int(s.center.col - reach)),
              c1 = std::min(n - 1, int(s.center.col + reach));
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) {
        const double h = heightAt(s, r, c, px_per_m);
        if (h < 0) continue;
        const float d = static_cast<float>(o.camera_height - h);
        if (d >= scene.depth.at<float>(r, c)) continue;
        scene.depth.at<float>(r, c) = d;
        scene.mask.at<uchar>(r, c) = 255;
        const double shade = 0.6 + 0.4 * std::min(1.0, h / 0.1);
        for (int ch = 0; ch < 3; ++ch)
          scene.rgb.at<cv::Vec3b>(r, c)[ch] = uchar(colors[k][ch] * shade);
      }
    }
    objectGrasps(s, px_per_m, o, scene.grasps);
  }
  return scene;
}

SynthSummary writeSyntheticDataset(const std::string& out_dir, const SynthOptions& o,
                                   bool progress) {
  namespace fs = std::filesystem;
  if (o.images <= 0) throw Error("--images must be positive");
  const auto start = std::chrono::steady_clock::now();
  SynthSummary summary;
  std::unique_ptr<ProgressBar> bar;
  if (progress) bar = std::make_unique<ProgressBar>(std::size_t(o.images), "synth", "img");
  for (int i = 0; i < o.images; ++i) {
    const SynthScene scene = synthesizeScene(o, i);
    const int object_set = i / std::max(1, o.views_per_object);
    const std::string object = fmt::format("synth{:05d}", object_set);
    const fs::path dir = fs::path(out_dir) / object;
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw Error("cannot create " + dir.string() + ": " + ec.message());
    const std::string stem =
        (dir / fmt::format("{}_{}", i % std::max(1, o.views_per_object), object)).string();
    writeJacquardGrasps(stem + "_grasps.txt", scene.grasps);
    writeDepthTiff(stem + "_perfect_depth.tiff", scene.depth);
    if (o.stereo) {
      Rng noise_rng = streamRng(o.seed ^ 0x5157u, std::uint64_t(i));
      std::normal_distribution<float> noise(0.0f, float(o.stereo_noise));
      cv::Mat stereo = scene.depth.clone();
      for (auto it = stereo.begin<float>(); it != stereo.end<float>(); ++it)
        *it += noise(noise_rng);
      writeDepthTiff(stem + "_stereo_depth.tiff", stereo);
    }
    writeImage(stem + "_RGB.png", scene.rgb);
    writeImage(stem + "_mask.png", scene.mask);
    ++summary.images;
    summary.grasps += long(scene.grasps.size());
    if (bar) bar->advance();
  }
  if (bar) bar->finish();
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace orangesim::grasp
