// render: the pinhole camera model. Image space is pixels: u along columns (right), v along rows
// (down), pixel (column c, row r) covering [c, c+1) x [r, r+1), so its centre is (c + 0.5,
// r + 0.5). The camera frame is the optical frame: z forward, x right, y down; depth is the
// distance along z (m). No GL here: the projection matrix is plain numbers.
#pragma once

#include <Eigen/Core>

#include "core/pose.h"

namespace orangesim::render {

struct CameraIntrinsics {
  int width = 640, height = 480;  // pixels
  double fx = 0, fy = 0;          // focal lengths (pixels)
  double cx = 0, cy = 0;          // principal point (pixels, continuous)
  double near = 0.3, far = 8.0;   // depth clip range (m)

  // Square pixels, principal point at the image centre, `horizontal_fov` in radians. Throws
  // orangesim::Error for a non-positive size, a field of view outside (0, pi) or a bad clip range.
  static CameraIntrinsics fromFieldOfView(int width, int height, double horizontal_fov,
                                          double near = 0.3, double far = 8.0);
  // Throws orangesim::Error unless the numbers describe a camera.
  void check() const;
};

// The head camera of ROBOT.md (Orbbec Astra-like): 640x480, 63 deg horizontal, 0.3-8 m.
CameraIntrinsics astraIntrinsics();

// The optical frame of a camera at `position` looking at `target` (world, m), image rows running
// down along the world's -z as far as the view allows; looking straight up or down, the rows run
// along world -x. Throws orangesim::Error when the two points coincide.
Pose lookAt(const Eigen::Vector3d& position, const Eigen::Vector3d& target);

class Camera {
 public:
  Camera(const CameraIntrinsics& intrinsics, const Pose& world_from_optical);

  const CameraIntrinsics& intrinsics() const { return k_; }
  const Pose& worldFromOptical() const { return world_from_optical_; }

  // Pixel coordinates (u, v) and depth (m) of a world point; depth <= 0 means behind the camera.
  Eigen::Vector3d project(const Eigen::Vector3d& world_point) const;
  // The world point at pixel coordinates (u, v) and depth (m): project's inverse.
  Eigen::Vector3d deproject(double u, double v, double depth) const;

  // OpenGL's view and projection matrices (column vectors, GL's eye frame: x right, y up,
  // looking along -z; window row 0 at the bottom). Their product maps a world point to clip
  // coordinates whose window position is (u, height - v).
  Eigen::Matrix4f glView() const;
  Eigen::Matrix4f glProjection() const;
  // Metric depth along the optical axis from a window depth in [0, 1] of glProjection(); 0 for
  // the far plane (nothing drawn there).
  double depthFromWindow(double window_depth) const;

 private:
  CameraIntrinsics k_;
  Pose world_from_optical_;
};

}  // namespace orangesim::render
