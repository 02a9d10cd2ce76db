#include "camera.hpp"

#include <cmath>

namespace kneewalk::video {

Vec3 unit_vector(const Vec3& v) { return (1.0 / std::sqrt(v.dot(v))) * v; }

Mat4 perspective(double fovy, double aspect, double near, double far) {
  const double f = 1.0 / std::tan(0.5 * fovy);
  Mat4 m = Mat4::Zero();
  m(0, 0) = f / aspect;
  m(1, 1) = f;
  m(2, 2) = (far + near) / (near - far);
  m(3, 2) = -1.0;
  m(2, 3) = 2.0 * far * near / (near - far);
  return m;
}

Mat4 look_at(const Vec3& eye, const Vec3& centre, const Vec3& up) {
  const Vec3 f = unit_vector(centre - eye);
  const Vec3 s = unit_vector(f.cross(up));
  const Vec3 u = s.cross(f);
  Mat4 m;
  m << s.x(), s.y(), s.z(), -s.dot(eye), u.x(), u.y(), u.z(), -u.dot(eye), -f.x(), -f.y(), -f.z(), f.dot(eye), 0, 0, 0,
      1;
  return m;
}

Mat4 ortho(double left, double right, double bottom, double top) {
  Mat4 m = Mat4::Zero();
  m(0, 0) = 2.0 / (right - left);
  m(1, 1) = 2.0 / (top - bottom);
  m(2, 2) = -1.0;
  m(0, 3) = -(right + left) / (right - left);
  m(1, 3) = -(top + bottom) / (top - bottom);
  m(3, 3) = 1.0;
  return m;
}

Mat4 flatten_onto_ground(const Vec3& toward_light) {
  Mat4 m = Mat4::Identity();
  m(0, 2) = -toward_light.x() / toward_light.z();
  m(1, 2) = -toward_light.y() / toward_light.z();
  m(2, 2) = 0.0;
  return m;
}

Vec3 orbit_eye(const Vec3& target, double distance, double yaw, double pitch) {
  return target + distance * Vec3(std::sin(yaw) * std::cos(pitch), -std::cos(yaw) * std::cos(pitch), std::sin(pitch));
}

double horizon_ndc(double pitch, double fovy) { return std::tan(pitch) / std::tan(0.5 * fovy); }

std::optional<Eigen::Vector2d> project_to_pixel(const Mat4& view_projection, const Vec3& p, int width, int height) {
  const Eigen::Vector4d clip = view_projection * Eigen::Vector4d(p.x(), p.y(), p.z(), 1.0);
  const double w = clip.w();
  if (!(w > 1e-9)) return std::nullopt;
  return Eigen::Vector2d(0.5 * (clip.x() / w + 1.0) * width, 0.5 * (1.0 - clip.y() / w) * height);
}

}  // namespace kneewalk::video
