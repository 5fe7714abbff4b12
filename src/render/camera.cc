#include "render/camera.h"

#include "core/units.h"

#include <cmath>
#include <string>

#include "core/error.h"

namespace orangesim::render {

CameraIntrinsics CameraIntrinsics::fromFieldOfView(int width, int height, double horizontal_fov,
                                                   double near, double far) {
  if (!(horizontal_fov > 0 && horizontal_fov < kPi))
    throw Error("camera: horizontal field of view must be in (0, pi) rad, not " +
                std::to_string(horizontal_fov));
  CameraIntrinsics k;
  k.width = width;
  k.height = height;
  k.fx = k.fy = 0.5 * width / std::tan(0.5 * horizontal_fov);
  k.cx = 0.5 * width;
  k.cy = 0.5 * height;
  k.near = near;
  k.far = far;
  k.check();
  return k;
}

void CameraIntrinsics::check() const {
  if (width < 1 || height < 1)
    throw Error("camera: image size must be positive, not " + std::to_string(width) + "x" +
                std::to_string(height));
  if (!(fx > 0) || !(fy > 0) || !std::isfinite(fx) || !std::isfinite(fy))
    throw Error("camera: focal lengths must be positive and finite");
  if (!std::isfinite(cx) || !std::isfinite(cy))
    throw Error("camera: the principal point must be finite");
  if (!(near > 0) || !(far > near) || !std::isfinite(far))
    throw Error("camera: the clip range needs 0 < near < far, not " + std::to_string(near) +
                " to " + std::to_string(far) + " m");
}

CameraIntrinsics astraIntrinsics() {
  return CameraIntrinsics::fromFieldOfView(640, 480, 63.0 * kPi / 180.0, 0.3, 8.0);
}

Pose lookAt(const Eigen::Vector3d& position, const Eigen::Vector3d& target) {
  const Eigen::Vector3d forward = target - position;
  if (!(forward.norm() > 1e-9)) throw Error("camera: look_at must differ from the position");
  const Eigen::Vector3d z = forward.normalized();
  Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ());
  if (x.norm() < 1e-6) x = z.cross(Eigen::Vector3d::UnitX());  // straight up or down
  x.normalize();
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = z.cross(x);
  r.col(2) = z;
  Pose p = Pose::Identity();
  p.translate(position);
  p.rotate(r);
  return p;
}

Camera::Camera(const CameraIntrinsics& intrinsics, const Pose& world_from_optical)
    : k_(intrinsics), world_from_optical_(world_from_optical) {
  k_.check();
}

Eigen::Vector3d Camera::project(const Eigen::Vector3d& world_point) const {
  const Eigen::Vector3d p = world_from_optical_.inverse() * world_point;
  return {k_.fx * p.x() / p.z() + k_.cx, k_.fy * p.y() / p.z() + k_.cy, p.z()};
}

Eigen::Vector3d Camera::deproject(double u, double v, double depth) const {
  const Eigen::Vector3d p((u - k_.cx) * depth / k_.fx, (v - k_.cy) * depth / k_.fy, depth);
  return world_from_optical_ * p;
}

Eigen::Matrix4f Camera::glView() const {
  // GL's eye frame is the optical frame turned half a turn about x (y up, looking along -z).
  Eigen::Matrix4d flip = Eigen::Matrix4d::Identity();
  flip(1, 1) = -1;
  flip(2, 2) = -1;
  return (flip * world_from_optical_.inverse().matrix()).cast<float>();
}

Eigen::Matrix4f Camera::glProjection() const {
  const double w = k_.width, h = k_.height, n = k_.near, f = k_.far;
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = 2 * k_.fx / w;
  p(0, 2) = 1 - 2 * k_.cx / w;
  p(1, 1) = 2 * k_.fy / h;
  p(1, 2) = 2 * k_.cy / h - 1;
  p(2, 2) = -(f + n) / (f - n);
  p(2, 3) = -2 * f * n / (f - n);
  p(3, 2) = -1;
  return p.cast<float>();
}

double Camera::depthFromWindow(double window_depth) const {
  if (window_depth >= 1.0) return 0.0;
  const double n = k_.near, f = k_.far;
  const double z_ndc = 2 * window_depth - 1;
  return 2 * f * n / ((f + n) - z_ndc * (f - n));
}

}  // namespace orangesim::render
