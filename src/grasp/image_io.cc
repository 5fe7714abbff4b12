#include "grasp/image_io.h"

#include <cstdint>
#include <fstream>
#include <vector>

#include <tiffio.h>
#include <opencv2/imgcodecs.hpp>

#include "core/error.h"

namespace orangesim::grasp {
namespace {

std::uint32_t bigEndian32(const unsigned char* p) {
  return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) |
         p[3];
}

// Reads an unsigned integer of `bytes` bytes from a TIFF stream in its byte order.
std::uint32_t tiffNumber(const unsigned char* p, int bytes, bool little) {
  std::uint32_t v = 0;
  for (int i = 0; i < bytes; ++i) {
    const int k = little ? bytes - 1 - i : i;
    v = (v << 8) | p[k];
  }
  return v;
}

// Width and height tags (256, 257) of the first IFD of a classic TIFF; false if not found.
bool tiffSize(std::ifstream& in, cv::Size& size) {
  unsigned char head[8];
  in.seekg(0);
  if (!in.read(reinterpret_cast<char*>(head), 8)) return false;
  const bool little = head[0] == 'I';
  if (tiffNumber(head + 2, 2, little) != 42) return false;
  in.seekg(tiffNumber(head + 4, 4, little));
  unsigned char count_bytes[2];
  if (!in.read(reinterpret_cast<char*>(count_bytes), 2)) return false;
  const std::uint32_t count = tiffNumber(count_bytes, 2, little);
  std::vector<unsigned char> entries(count * 12u);
  if (!in.read(reinterpret_cast<char*>(entries.data()), std::streamsize(entries.size())))
    return false;
  int width = -1, height = -1;
  for (std::uint32_t i = 0; i < count; ++i) {
    const unsigned char* e = entries.data() + 12 * i;
    const std::uint32_t tag = tiffNumber(e, 2, little), type = tiffNumber(e + 2, 2, little);
    const std::uint32_t value =
        type == 3 ? tiffNumber(e + 8, 2, little) : tiffNumber(e + 8, 4, little);
    if (tag == 256) width = int(value);
    if (tag == 257) height = int(value);
  }
  if (width <= 0 || height <= 0) return false;
  size = {width, height};
  return true;
}

}  // namespace

cv::Mat readDepth(const std::string& path) {
  cv::Mat raw = cv::imread(path, cv::IMREAD_UNCHANGED);
  if (raw.empty()) throw fileError(path, 0, "cannot read depth image (missing or not an image)");
  if (raw.channels() != 1) {
    throw fileError(path, 0,
                    "depth image has " + std::to_string(raw.channels()) + " channels, expected 1");
  }
  cv::Mat depth;
  switch (raw.depth()) {
    case CV_32F:
      depth = raw;
      break;
    case CV_64F:
      raw.convertTo(depth, CV_32F);
      break;
    case CV_16U:
      raw.convertTo(depth, CV_32F, 1e-3);
      break;
    default:
      throw fileError(path, 0, "depth image must be float (metres) or 16-bit (millimetres)");
  }
  return depth;
}

void writeDepthTiff(const std::string& path, const cv::Mat& depth) {
  if (depth.type() != CV_32F) throw Error("depth for " + path + " must be CV_32F metres");
  // libtiff directly: OpenCV 4.6 writes float TIFFs uncompressed (4 MB at 1024 x 1024). Deflate
  // without a predictor: the floating-point predictor (3) would shrink depth further, but
  // tifffile (and imageio through it) decode it only with the imagecodecs package, which Debian
  // does not have, and GG-CNN's loader reads Jacquard depth with them.
  TIFF* tif = TIFFOpen(path.c_str(), "w");
  if (!tif) throw fileError(path, 0, "cannot write depth image");
  const cv::Mat d = depth.isContinuous() ? depth : depth.clone();
  TIFFSetField(tif, TIFFTAG_IMAGEWIDTH, std::uint32_t(d.cols));
  TIFFSetField(tif, TIFFTAG_IMAGELENGTH, std::uint32_t(d.rows));
  TIFFSetField(tif, TIFFTAG_SAMPLESPERPIXEL, std::uint16_t(1));
  TIFFSetField(tif, TIFFTAG_BITSPERSAMPLE, std::uint16_t(32));
  TIFFSetField(tif, TIFFTAG_SAMPLEFORMAT, std::uint16_t(SAMPLEFORMAT_IEEEFP));
  TIFFSetField(tif, TIFFTAG_PHOTOMETRIC, std::uint16_t(PHOTOMETRIC_MINISBLACK));
  TIFFSetField(tif, TIFFTAG_PLANARCONFIG, std::uint16_t(PLANARCONFIG_CONTIG));
  TIFFSetField(tif, TIFFTAG_COMPRESSION, std::uint16_t(COMPRESSION_ADOBE_DEFLATE));
  TIFFSetField(tif, TIFFTAG_ROWSPERSTRIP, TIFFDefaultStripSize(tif, 0));
  bool ok = true;
  // libtiff may encode in place in the buffer it is given, so each row goes through a copy: the
  // caller's image stays as it was.
  std::vector<float> row(std::size_t(d.cols));
  for (int r = 0; r < d.rows && ok; ++r) {
    std::copy(d.ptr<float>(r), d.ptr<float>(r) + d.cols, row.begin());
    ok = TIFFWriteScanline(tif, row.data(), std::uint32_t(r), 0) == 1;
  }
  TIFFClose(tif);
  if (!ok) throw fileError(path, 0, "failed writing depth image");
}

cv::Size readImageSize(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw fileError(path, 0, "cannot open image");
  unsigned char head[24] = {};
  in.read(reinterpret_cast<char*>(head), sizeof head);
  static const unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (in.gcount() == 24 && std::equal(kPng, kPng + 8, head)) {
    return {int(bigEndian32(head + 16)), int(bigEndian32(head + 20))};
  }
  in.clear();
  cv::Size size;
  if ((head[0] == 'I' && head[1] == 'I') || (head[0] == 'M' && head[1] == 'M')) {
    if (tiffSize(in, size)) return size;
  }
  cv::Mat image = cv::imread(path, cv::IMREAD_UNCHANGED);
  if (image.empty()) throw fileError(path, 0, "cannot read image (not an image?)");
  return image.size();
}

void writeImage(const std::string& path, const cv::Mat& image) {
  bool ok = false;
  try {
    ok = cv::imwrite(path, image);
  } catch (const cv::Exception& e) {
    throw fileError(path, 0, std::string("cannot write image: ") + e.what());
  }
  if (!ok) throw fileError(path, 0, "cannot write image");
}

}  // namespace orangesim::grasp
