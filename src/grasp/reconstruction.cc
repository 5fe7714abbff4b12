#include "grasp/reconstruction.h"

#include <atomic>
#include <chrono>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <thread>

#include <fmt/format.h>

#include "core/error.h"
#include "core/progress.h"
#include "grasp/image_io.h"
#include "grasp/pictures.h"
#include "grasp/view.h"

namespace orangesim::grasp {
namespace {

int effectiveCrop(const Dataset& d, int crop) {
  if (crop >= 0) return crop;
  return d.format() == DatasetFormat::kCornell ? 300 : 0;
}

ImageView viewFor(const std::vector<GraspRect>& rects, cv::Size size,
                  const ReconstructionOptions& o) {
  ImagePoint centroid;
  for (const auto& g : rects) {
    centroid.row += g.center.row / double(rects.size());
    centroid.col += g.center.col / double(rects.size());
  }
  return ImageView::fit(size, o.maps.size, o.crop, centroid);
}

void writePictures(const Dataset& dataset, std::size_t i, const ReconstructionOptions& o) {
  const auto rects = dataset.grasps(i);
  if (rects.empty()) return;
  const ImageView view = viewFor(rects, dataset.imageSize(i), o);
  std::vector<GraspRect> map_rects;
  for (const auto& g : rects) map_rects.push_back(view.toMap(g));
  MapBuilder builder(o.maps);
  OrangeMaps om;
  GgcnnMaps gm;
  builder.buildOrange(map_rects, om);
  builder.buildGgcnn(map_rects, gm);
  cv::Mat background(o.maps.size, o.maps.size, CV_8UC3, cv::Scalar(40, 40, 40));
  if (!dataset.samples()[i].depth.empty()) background = depthToBgr(view.apply(dataset.depth(i), 0));
  cv::Mat strip;
  cv::hconcat(orangePanels(background, om, decodeOrange(om, o.maps.width_scale)),
              ggcnnPanel(background, gaussianBlur(gm.quality, o.ggcnn.quality_sigma),
                         decodeGgcnn(gm, o.ggcnn)),
              strip);
  writeImage(
      (std::filesystem::path(o.picture_dir) / (dataset.samples()[i].name + "_maps.png")).string(),
      strip);
}

std::string percent(double f) { return fmt::format("{:.2f}", 100.0 * f); }

}  // namespace

ImageScores reconstructImage(const std::vector<GraspRect>& rects, cv::Size image_size,
                             const ReconstructionOptions& o, MapBuilder& builder,
                             OrangeMaps& orange, GgcnnMaps& ggcnn) {
  const ImageView view = viewFor(rects, image_size, o);
  std::vector<GraspRect> map_rects;
  map_rects.reserve(rects.size());
  for (const auto& g : rects) map_rects.push_back(view.toMap(g));

  // The exact IoU does not depend on the scale; the reference code counts pixels at the map's,
  // so the raster IoU is taken there (decoded grasps as they are, the truth in map pixels).
  const bool in_map = o.match.iou == IouMethod::kRaster;
  auto score = [&](const GraspRect& decoded) {
    return in_map ? bestMatch(decoded, map_rects, o.match).best_iou
                  : bestMatch(view.toImage(decoded), rects, o.match).best_iou;
  };
  ImageScores s;
  builder.buildOrange(map_rects, orange);
  const OrangeDecoding d = decodeOrange(orange, o.maps.width_scale);
  s.orange_iou = score(d.best.rect);

  builder.buildGgcnn(map_rects, ggcnn);
  if (const auto g = decodeGgcnn(ggcnn, o.ggcnn)) s.ggcnn_iou = score(g->rect);
  return s;
}

namespace {

// One image's share of the reconstruction.
struct Outcome {
  ImageScores scores;
  bool has_grasps = false;
  long lines = 0;
  int skipped = 0;
};

// The first n images' outcomes, on o.threads threads (each with its own map builder); the first
// error any of them meets is rethrown once all have stopped.
std::vector<Outcome> reconstructImages(const Dataset& dataset, std::size_t n,
                                       const ReconstructionOptions& o) {
  std::vector<Outcome> outcomes(n);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  std::unique_ptr<ProgressBar> bar;
  if (o.progress) bar = std::make_unique<ProgressBar>(n, "maps", "img");
  auto worker = [&] {
    MapBuilder builder(o.maps);
    OrangeMaps om;
    GgcnnMaps gm;
    for (std::size_t i; !failed && (i = next++) < n;) {
      try {
        Outcome& out = outcomes[i];
        const auto rects = dataset.grasps(i, &out.skipped);
        out.lines = static_cast<long>(rects.size());
        out.has_grasps = !rects.empty();
        if (out.has_grasps)
          out.scores = reconstructImage(rects, dataset.imageSize(i), o, builder, om, gm);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        failed = true;
      }
      if (bar) bar->advance();
    }
  };
  const unsigned threads =
      o.threads > 0 ? unsigned(o.threads) : std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < std::min<std::size_t>(threads, std::max<std::size_t>(n, 1)); ++t)
    pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (bar) bar->finish();
  if (error) std::rethrow_exception(error);
  return outcomes;
}

}  // namespace

ReconstructionResult reconstructDataset(const Dataset& dataset,
                                        const ReconstructionOptions& options) {
  ReconstructionOptions o = options;
  o.crop = effectiveCrop(dataset, options.crop);
  const std::size_t n = o.limit > 0 ? std::min(o.limit, dataset.size()) : dataset.size();
  const auto start = std::chrono::steady_clock::now();
  ReconstructionResult r;
  for (const Outcome& out : reconstructImages(dataset, n, o)) {
    r.rectangles += out.lines;
    r.skipped_nan += out.skipped;
    if (!out.has_grasps) {
      ++r.no_grasps;
      continue;
    }
    ++r.images;
    r.orange.add(out.scores.orange_iou, o.rule);
    r.ggcnn.add(out.scores.ggcnn_iou, o.rule);
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // None when nothing was scored: the caller reports that as an error and leaves no folder.
  if (o.pictures > 0 && !o.picture_dir.empty() && r.images > 0) {
    std::filesystem::create_directories(o.picture_dir);
    for (std::size_t i = 0; i < std::min<std::size_t>(n, std::size_t(o.pictures)); ++i)
      writePictures(dataset, i, o);
  }
  return r;
}

Table reconstructionCsvTable(const ReconstructionResult& r) {
  Table t{{"representation", "iou_0.25", "iou_0.30", "iou_0.50"}, {}};
  for (const auto& [name, acc] : {std::pair{"ggcnn", &r.ggcnn}, std::pair{"orange", &r.orange}}) {
    t.rows.push_back({name, fmt::format("{:.4f}", acc->fraction(0)),
                      fmt::format("{:.4f}", acc->fraction(1)),
                      fmt::format("{:.4f}", acc->fraction(2))});
  }
  return t;
}

Table reconstructionReportTable(const ReconstructionResult& r) {
  Table t{{"representation", "IoU 0.25 (%)", "IoU 0.30 (%)", "IoU 0.50 (%)", "paper, Jacquard (%)"},
          {}};
  t.rows.push_back({"GG-CNN maps", percent(r.ggcnn.fraction(0)), percent(r.ggcnn.fraction(1)),
                    percent(r.ggcnn.fraction(2)), "96.24 / 94.96 / 84.72"});
  t.rows.push_back({"ORANGE maps", percent(r.orange.fraction(0)), percent(r.orange.fraction(1)),
                    percent(r.orange.fraction(2)), "97.32 / 95.83 / 89.38"});
  return t;
}

}  // namespace orangesim::grasp
