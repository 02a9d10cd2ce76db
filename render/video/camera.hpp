#pragma once
// The 3-D view's geometry on Eigen types: a camera orbiting the point it looks at, its look-at
// view and perspective projection as OpenGL's fixed-function pipeline takes them, the two
// transforms of the shadow pass (an orthographic view of the ground and the flattening of a
// solid along the light onto it), and where a point of the scene lands in the frame.
// Coordinates are the scene's: x forward, y to the walker's left, z up; a view looks down -z.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <optional>

namespace kneewalk::video {

using Vec3 = Eigen::Vector3d;
using Mat4 = Eigen::Matrix4d;  // column-major, as glLoadMatrixd takes it

// `v` over its length, as `v` times the reciprocal of the length. Eigen's normalized() divides
// instead, which rounds differently and would move the walker's vertices in the last bit.
Vec3 unit_vector(const Vec3& v);

// gluPerspective: `fovy` [rad] the vertical field of view, `aspect` width over height, `near`
// and `far` the distances of the clipping planes (mapped to depths -1 and 1).
Mat4 perspective(double fovy, double aspect, double near, double far);

// gluLookAt: the view from `eye` toward `centre` with `up` upward in the image, a rotation and
// a translation taking the eye to the origin and `centre` onto the -z axis.
Mat4 look_at(const Vec3& eye, const Vec3& centre, const Vec3& up);

// glOrtho over x in [left, right], y in [bottom, top] and depths -1 to 1: the ground seen from
// above, one texel per cell of that window.
Mat4 ortho(double left, double right, double bottom, double top);

// Moves every point along `toward_light` (a direction with z > 0) onto the ground plane z = 0:
// the shadow a directional light casts.
Mat4 flatten_onto_ground(const Vec3& toward_light);

// Where a camera `distance` from `target` sits when turned `yaw` [rad] about z from the -y side
// toward +x (ahead) and raised `pitch` [rad] above the level of `target`.
Vec3 orbit_eye(const Vec3& target, double distance, double yaw, double pitch);

// The height in normalized device coordinates (-1 bottom, 1 top) of the horizon, where a level
// line of sight lands, for a camera pitched `pitch` [rad] down with a vertical field of view
// `fovy` [rad].
double horizon_ndc(double pitch, double fovy);

// The pixel (x right, y down, pixel edges at whole numbers) where `p` lands in a width x height
// frame through `view_projection`; none when `p` is not in front of the camera.
std::optional<Eigen::Vector2d> project_to_pixel(const Mat4& view_projection, const Vec3& p, int width, int height);

}  // namespace kneewalk::video
