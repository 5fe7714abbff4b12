#include "grasp/decode.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "grasp/numpy_order.h"

namespace orangesim::grasp {
namespace {

// skimage.filters.gaussian's default truncation: radius = int(4 sigma + 0.5).
int kernelRadius(double sigma) { return static_cast<int>(4.0 * sigma + 0.5); }

cv::Mat gaussianKernel(double sigma) {
  return cv::getGaussianKernel(2 * kernelRadius(sigma) + 1, sigma, CV_64F);
}

DecodedGrasp orangeGraspAt(const OrangeMaps& maps, int bin, int row, int col, double score,
                           const OrangeDecodeOptions& o) {
  DecodedGrasp d;
  d.bin = bin;
  d.score = score;
  d.rect.center = {double(row), double(col)};
  d.rect.angle = wrapAngle(0.5 * std::atan2(gaussianAt(maps.sin2[bin], row, col, o.sigma),
                                            gaussianAt(maps.cos2[bin], row, col, o.sigma)));
  // A network's width output can dip below 0; no gripper opens less than closed.
  d.rect.opening =
      o.width_scale * std::max(0.0, gaussianAt(maps.width[bin], row, col, o.sigma / 2));
  d.rect.jaw = d.rect.opening / 2;
  return d;
}

// Bounding box of the non-zero pixels of a CV_32F image (empty when all are zero).
cv::Rect nonZeroBounds(const cv::Mat& image) {
  int row0 = image.rows, row1 = -1, col0 = image.cols, col1 = -1;
  for (int r = 0; r < image.rows; ++r) {
    const float* p = image.ptr<float>(r);
    int first = -1, last = -1;
    for (int c = 0; c < image.cols; ++c) {
      if (p[c] != 0.0f) {
        if (first < 0) first = c;
        last = c;
      }
    }
    if (first < 0) continue;
    row0 = std::min(row0, r);
    row1 = r;
    col0 = std::min(col0, first);
    col1 = std::max(col1, last);
  }
  if (row1 < 0) return {};
  return {col0, row0, col1 - col0 + 1, row1 - row0 + 1};
}

}  // namespace

cv::Mat finalQuality(const OrangeMaps& maps, int bin) {
  cv::Mat q;
  cv::multiply(maps.quality[bin], maps.graspability, q);
  cv::multiply(q, maps.occupancy[bin], q);
  return q;
}

OrangeDecoding decodeOrange(const OrangeMaps& maps, const OrangeDecodeOptions& options) {
  OrangeDecoding out;
  if (maps.bins() == 0) return out;
  cv::Mat q;
  const cv::Size size = maps.quality[0].size();
  // A border that leaves nothing is ignored rather than leaving no grasp.
  const int border =
      std::clamp(options.peaks.border, 0, std::max(0, (std::min(size.width, size.height) - 1) / 2));
  const cv::Rect inner(border, border, size.width - 2 * border, size.height - 2 * border);
  for (int b = 0; b < maps.bins(); ++b) {
    cv::multiply(maps.quality[b], maps.graspability, q);
    cv::multiply(q, maps.occupancy[b], q);
    if (options.sigma > 0) q = gaussianBlur(q, options.sigma);
    double best;
    cv::Point at;
    cv::minMaxLoc(q(inner), nullptr, &best, nullptr, &at);
    at += inner.tl();
    out.per_bin.push_back(orangeGraspAt(maps, b, at.y, at.x, best, options));
    if (b == 0 || best > out.best.score) out.best = out.per_bin.back();
    if (options.peaks.per_bin <= 1) continue;
    // The argmax is a local maximum too, and the highest: it comes first and is dropped here.
    int kept = 1;
    for (const cv::Point& p :
         findPeaks(q, options.peaks.distance, 0.0, options.peaks.per_bin, border)) {
      if (kept == options.peaks.per_bin) break;
      if (p == at) continue;
      out.runners_up.push_back(orangeGraspAt(maps, b, p.y, p.x, q.at<float>(p), options));
      ++kept;
    }
  }
  return out;
}

double gaussianAt(const cv::Mat& image, int row, int col, double sigma) {
  if (sigma <= 0) return image.at<float>(row, col);
  static thread_local double cached_sigma = -1;
  static thread_local cv::Mat kernel;
  if (sigma != cached_sigma) {
    kernel = gaussianKernel(sigma);
    cached_sigma = sigma;
  }
  const int radius = kernelRadius(sigma);
  const double* k = kernel.ptr<double>();
  double sum = 0;
  for (int i = -radius; i <= radius; ++i) {
    const float* p = image.ptr<float>(std::clamp(row + i, 0, image.rows - 1));
    double line = 0;
    for (int j = -radius; j <= radius; ++j)
      line += k[j + radius] * p[std::clamp(col + j, 0, image.cols - 1)];
    sum += k[i + radius] * line;
  }
  return sum;
}

cv::Mat gaussianBlur(const cv::Mat& image, double sigma) {
  if (sigma <= 0) return image.clone();
  // Outside the non-zero pixels grown by the kernel radius the blur is exactly 0, so only that
  // window is filtered (ground-truth maps are mostly empty). OpenCV reads the real neighbours
  // of a sub-matrix, so the window's values equal the full blur's.
  const int radius = kernelRadius(sigma);
  const cv::Rect nonzero = nonZeroBounds(image);
  cv::Mat out = cv::Mat::zeros(image.size(), CV_32F);
  if (nonzero.empty()) return out;
  const cv::Rect window = (nonzero + cv::Size(2 * radius, 2 * radius)) - cv::Point(radius, radius);
  const cv::Rect roi = window & cv::Rect(0, 0, image.cols, image.rows);
  cv::Mat k = gaussianKernel(sigma), dst = out(roi);
  cv::sepFilter2D(image(roi), dst, CV_32F, k, k, cv::Point(-1, -1), 0, cv::BORDER_REPLICATE);
  return out;
}

namespace {

// One pass of scipy.ndimage.correlate1d for a symmetric kernel (mode 'nearest'): out[i] =
// in[i] w0 + sum over j = r..1 of (in[i - j] + in[i + j]) w_j, in double, stored as float.
void correlateLine(const std::vector<double>& line, int radius, const std::vector<double>& w,
                   float* out, std::ptrdiff_t stride) {
  const int n = int(line.size()) - 2 * radius;
  for (int i = 0; i < n; ++i) {
    const double* centre = line.data() + radius + i;
    double sum = centre[0] * w[std::size_t(radius)];
    for (int j = radius; j >= 1; --j) sum += (centre[-j] + centre[j]) * w[std::size_t(radius - j)];
    out[std::ptrdiff_t(i) * stride] = float(sum);
  }
}

}  // namespace

cv::Mat gaussianBlurAsScipy(const cv::Mat& image, double sigma) {
  CV_Assert(image.type() == CV_32F);
  if (sigma <= 0) return image.clone();
  const int radius = kernelRadius(sigma);
  // scipy's _gaussian_kernel1d: exp(-x^2 / (2 sigma^2)) for x = -r..r, over its sum.
  std::vector<double> w(std::size_t(2 * radius + 1));
  double total = 0;
  for (int x = -radius; x <= radius; ++x)
    total += w[std::size_t(x + radius)] = std::exp(-0.5 / (sigma * sigma) * x * x);
  for (double& v : w) v /= total;
  cv::Mat down(image.size(), CV_32F), out(image.size(), CV_32F);
  auto line = [&](const cv::Mat& from, bool column, int index) {
    const int n = column ? from.rows : from.cols;
    std::vector<double> l(std::size_t(n + 2 * radius));
    for (int k = -radius; k < n + radius; ++k) {
      const int at = std::clamp(k, 0, n - 1);
      l[std::size_t(k + radius)] = column ? from.at<float>(at, index) : from.at<float>(index, at);
    }
    return l;
  };
  for (int c = 0; c < image.cols; ++c)
    correlateLine(line(image, true, c), radius, w, down.ptr<float>(0) + c, down.cols);
  for (int r = 0; r < image.rows; ++r)
    correlateLine(line(down, false, r), radius, w, out.ptr<float>(r), 1);
  return out;
}

std::vector<cv::Point> findPeaks(const cv::Mat& image, int min_distance, double threshold,
                                 int count, int border, PeakTies ties) {
  std::vector<cv::Point> peaks;
  if (count <= 0 || image.empty()) return peaks;
  const cv::Rect inner(border, border, image.cols - 2 * border, image.rows - 2 * border);
  if (inner.width <= 0 || inner.height <= 0) return peaks;
  if (count == 1 && ties == PeakTies::kRowOrder) {
    // The global maximum is always a local maximum: the peak search reduces to an argmax.
    double best;
    cv::Point at;
    cv::minMaxLoc(image(inner), nullptr, &best, nullptr, &at);
    if (best > threshold) peaks.push_back(at + inner.tl());
    return peaks;
  }
  cv::Mat dilated;
  const int k = 2 * std::max(min_distance, 0) + 1;
  cv::dilate(image, dilated, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(k, k)),
             cv::Point(-1, -1), 1, cv::BORDER_REPLICATE);
  std::vector<std::pair<float, cv::Point>> candidates;
  for (int r = inner.y; r < inner.y + inner.height; ++r) {
    for (int c = inner.x; c < inner.x + inner.width; ++c) {
      const float v = image.at<float>(r, c);
      if (v > threshold && v >= dilated.at<float>(r, c)) candidates.push_back({v, {c, r}});
    }
  }
  if (ties == PeakTies::kNumpyArgsort) {
    // peak_local_max: np.argsort(-values) over the candidates in row order.
    std::vector<float> negated(candidates.size());
    for (std::size_t i = 0; i < candidates.size(); ++i) negated[i] = -candidates[i].first;
    std::vector<std::pair<float, cv::Point>> sorted;
    sorted.reserve(candidates.size());
    for (std::size_t i : numpyArgsort(negated)) sorted.push_back(candidates[i]);
    candidates = std::move(sorted);
  } else {
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const auto& a, const auto& b) { return a.first > b.first; });
  }
  for (const auto& candidate : candidates) {
    const cv::Point& p = candidate.second;  // a structured binding cannot be captured in C++17
    bool far = std::all_of(peaks.begin(), peaks.end(), [&](const cv::Point& q) {
      return std::max(std::abs(q.x - p.x), std::abs(q.y - p.y)) > min_distance;
    });
    if (far) peaks.push_back(p);
    if (static_cast<int>(peaks.size()) == count) break;
  }
  return peaks;
}

std::optional<DecodedGrasp> decodeGgcnn(const GgcnnMaps& maps, const GgcnnDecodeOptions& o) {
  const cv::Mat quality = o.compat_numpy_peak_ties
                              ? gaussianBlurAsScipy(maps.quality, o.quality_sigma)
                              : gaussianBlur(maps.quality, o.quality_sigma);
  const int border = o.compat_exclude_border ? o.min_distance : 0;
  const auto peaks =
      findPeaks(quality, o.min_distance, o.threshold, 1, border,
                o.compat_numpy_peak_ties ? PeakTies::kNumpyArgsort : PeakTies::kRowOrder);
  if (peaks.empty()) return std::nullopt;
  const int r = peaks[0].y, c = peaks[0].x;
  DecodedGrasp d;
  d.score = quality.at<float>(r, c);
  d.rect.center = {double(r), double(c)};
  if (o.compat_blur_raw_angle) {
    cv::Mat raw(maps.cos2.size(), CV_32F);
    for (int i = 0; i < raw.rows; ++i) {
      for (int j = 0; j < raw.cols; ++j) {
        raw.at<float>(i, j) =
            0.5f * std::atan2(maps.sin2.at<float>(i, j), maps.cos2.at<float>(i, j));
      }
    }
    d.rect.angle = wrapAngle(gaussianAt(raw, r, c, o.angle_sigma));
  } else {
    d.rect.angle = wrapAngle(0.5 * std::atan2(gaussianAt(maps.sin2, r, c, o.angle_sigma),
                                              gaussianAt(maps.cos2, r, c, o.angle_sigma)));
  }
  d.rect.opening = o.width_scale * std::max(0.0, gaussianAt(maps.width, r, c, o.width_sigma));
  d.rect.jaw = d.rect.opening / 2;
  return d;
}

}  // namespace orangesim::grasp
