// The 3-D view's geometry, in the order of camera.hpp: each transform against a point whose
// image is known without it.
#include "video/camera.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace kneewalk::video {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTol = 1e-12;

Vec3 transform_point(const Mat4& m, const Vec3& p) {
  const Eigen::Vector4d q = m * Eigen::Vector4d(p.x(), p.y(), p.z(), 1.0);
  return q.head<3>() / q.w();
}

void expect_near(const Vec3& a, const Vec3& b, double tol = kTol) {
  EXPECT_NEAR(a.x(), b.x(), tol);
  EXPECT_NEAR(a.y(), b.y(), tol);
  EXPECT_NEAR(a.z(), b.z(), tol);
}

TEST(VideoCamera, UnitVectorHasLengthOneAndKeepsTheDirection) {
  const Vec3 v = unit_vector(Vec3(3, 0, 4));
  EXPECT_NEAR(v.norm(), 1.0, kTol);
  expect_near(v, Vec3(0.6, 0, 0.8));
}

TEST(VideoCamera, PerspectiveMapsTheClippingPlanesAndTheFieldOfView) {
  const double fovy = 30 * kPi / 180, aspect = 16.0 / 9.0, near = 0.5, far = 60;
  const Mat4 p = perspective(fovy, aspect, near, far);
  // On the view axis, the near plane has depth -1 and the far plane +1.
  EXPECT_NEAR(transform_point(p, Vec3(0, 0, -near)).z(), -1.0, kTol);
  EXPECT_NEAR(transform_point(p, Vec3(0, 0, -far)).z(), 1.0, 1e-9);
  // Half the field of view up from the axis is the top edge; aspect times as far to the side
  // is the right edge.
  const double d = 2.0, half = d * std::tan(0.5 * fovy);
  EXPECT_NEAR(transform_point(p, Vec3(0, half, -d)).y(), 1.0, kTol);
  EXPECT_NEAR(transform_point(p, Vec3(aspect * half, 0, -d)).x(), 1.0, kTol);
}

TEST(VideoCamera, LookAtIsTheRotationTakingTheViewDirectionToMinusZ) {
  // From the origin toward +x with z up: forward goes to -z, up to +y, and +y (to the left of
  // the view) to -x.
  const Mat4 v = look_at(Vec3::Zero(), Vec3(1, 0, 0), Vec3(0, 0, 1));
  expect_near(transform_point(v, Vec3(1, 0, 0)), Vec3(0, 0, -1));
  expect_near(transform_point(v, Vec3(0, 0, 1)), Vec3(0, 1, 0));
  expect_near(transform_point(v, Vec3(0, 1, 0)), Vec3(-1, 0, 0));
  const Eigen::Matrix3d rotation = v.topLeftCorner(3, 3);
  EXPECT_NEAR(rotation.determinant(), 1.0, kTol);
}

TEST(VideoCamera, LookAtPutsTheEyeAtTheOriginAndTheCentreOnTheAxis) {
  const Vec3 eye(1, -2, 3), centre(4, 2, 3);  // 5 apart
  const Mat4 v = look_at(eye, centre, Vec3(0, 0, 1));
  expect_near(transform_point(v, eye), Vec3::Zero());
  expect_near(transform_point(v, centre), Vec3(0, 0, -5));
}

TEST(VideoCamera, OrthoMapsTheWindowOntoTheSquare) {
  const Mat4 o = ortho(-1, 3, 2, 6);
  expect_near(transform_point(o, Vec3(-1, 2, 0)), Vec3(-1, -1, 0));
  expect_near(transform_point(o, Vec3(3, 6, 0)), Vec3(1, 1, 0));
  expect_near(transform_point(o, Vec3(1, 4, 0)), Vec3(0, 0, 0));
}

TEST(VideoCamera, FlatteningMovesPointsAlongTheLightOntoTheGround) {
  const Vec3 toward_light(0.6, -0.45, 1.0);
  const Mat4 f = flatten_onto_ground(toward_light);
  const Vec3 ground(0.3, 0.2, 0.0);
  expect_near(transform_point(f, ground), ground);  // already on the ground: stays
  expect_near(transform_point(f, ground + 1.5 * toward_light), ground);
}

TEST(VideoCamera, OrbitEyeTurnsFromTheMinusYSideTowardPlusX) {
  const Vec3 target(2, 0, 0.5);
  expect_near(orbit_eye(target, 3, 0, 0), target + Vec3(0, -3, 0));
  expect_near(orbit_eye(target, 3, 0.5 * kPi, 0), target + Vec3(3, 0, 0));
  expect_near(orbit_eye(target, 3, 0.3, 0.5 * kPi), target + Vec3(0, 0, 3));
  EXPECT_NEAR((orbit_eye(target, 3.9, 0.56, 0.23) - target).norm(), 3.9, kTol);
}

TEST(VideoCamera, TheHorizonIsWhereALevelLineOfSightLands) {
  const int width = 640, height = 360;
  const double fovy = 30 * kPi / 180, pitch = 13 * kPi / 180;
  const Vec3 target(0, 0, 0.5);
  const Vec3 eye = orbit_eye(target, 3.9, 0.0, pitch);  // looking toward +y, pitched down
  const Mat4 vp = perspective(fovy, double(width) / height, 0.5, 1e6) * look_at(eye, target, Vec3(0, 0, 1));
  // Far along the level direction of the view, at the eye's height.
  const auto px = project_to_pixel(vp, eye + Vec3(0, 1e4, 0), width, height);
  ASSERT_TRUE(px.has_value());
  const double ndc_y = 1.0 - 2.0 * px->y() / height;
  EXPECT_NEAR(ndc_y, horizon_ndc(pitch, fovy), 1e-9);
  EXPECT_GT(ndc_y, 0.0);  // above the image centre: the camera looks down
}

TEST(VideoCamera, APointOnTheCameraAxisProjectsToTheImageCentre) {
  const int width = 1280, height = 720;
  const Vec3 target(5, 0, 0.5);
  const Vec3 eye = orbit_eye(target, 3.9, 32 * kPi / 180, 13 * kPi / 180);
  const Mat4 vp = perspective(30 * kPi / 180, double(width) / height, 0.5, 60) * look_at(eye, target, Vec3(0, 0, 1));
  for (double s : {0.2, 1.0, 4.0}) {
    const auto px = project_to_pixel(vp, eye + s * (target - eye), width, height);
    ASSERT_TRUE(px.has_value());
    EXPECT_NEAR(px->x(), 0.5 * width, 1e-9);
    EXPECT_NEAR(px->y(), 0.5 * height, 1e-9);
  }
}

TEST(VideoCamera, APointBehindTheCameraHasNoPixel) {
  const Vec3 eye(0, -4, 1), target(0, 0, 1);
  const Mat4 vp = perspective(0.5, 1.0, 0.5, 60) * look_at(eye, target, Vec3(0, 0, 1));
  EXPECT_FALSE(project_to_pixel(vp, eye - (target - eye), 64, 64).has_value());
  EXPECT_FALSE(project_to_pixel(vp, eye, 64, 64).has_value());
}

}  // namespace
}  // namespace kneewalk::video
