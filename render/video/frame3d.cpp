#include "frame3d.hpp"

#define GL_GLEXT_PROTOTYPES  // glBlendFuncSeparate (GL 1.4), exported by libOSMesa
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "camera.hpp"

namespace kneewalk::video {
namespace {

struct Rgba {
  float r, g, b, a;
};
constexpr Rgba kSupport{0.16f, 0.38f, 0.66f, 1}, kSupportFoot{0.42f, 0.60f, 0.82f, 1};
constexpr Rgba kSwing{0.90f, 0.48f, 0.14f, 1}, kSwingFoot{0.96f, 0.70f, 0.44f, 1};
constexpr Rgba kHip{0.22f, 0.24f, 0.28f, 1};
constexpr Rgba kSkyTop{0.55f, 0.68f, 0.83f, 1}, kHorizon{0.88f, 0.91f, 0.94f, 1};
constexpr Rgba kGround{0.80f, 0.77f, 0.72f, 1};

// Directions toward the lights (w = 0: directional). The key light casts the shadow.
const Vec3 kKeyLight{0.6, -0.45, 1.0};
const Vec3 kFillLight{-0.3, -1.0, 0.3};  // from the camera's side, lifting the faces it sees

constexpr double kFovY = 30.0 * std::numbers::pi / 180.0;
constexpr double kNear = 0.5, kFar = 60.0;
// Camera offset from the point it looks at: a three-quarter view from ahead of the walker and
// to its -y side, looking down a little.
constexpr double kCamDistance = 3.9;
constexpr double kCamYaw = 32.0 * std::numbers::pi / 180.0, kCamPitch = 13.0 * std::numbers::pi / 180.0;

// Triangles with per-vertex colour, normal and position, in GL_C4F_N3F_V3F layout.
class Mesh {
 public:
  void clear() { data_.clear(); }
  std::size_t vertices() const { return data_.size() / 10; }
  const float* data() const { return data_.data(); }
  Vec3 position(std::size_t v) const {  // each vertex is colour (4), normal (3), position (3)
    const float* p = data_.data() + 10 * v + 7;
    return {p[0], p[1], p[2]};
  }

  void vertex(const Vec3& p, const Vec3& n, Rgba c) {
    data_.insert(data_.end(), {c.r, c.g, c.b, c.a, float(n.x()), float(n.y()), float(n.z()), float(p.x()), float(p.y()),
                               float(p.z())});
  }
  void quad(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& na, const Vec3& nb, const Vec3& nc,
            const Vec3& nd, Rgba col) {
    vertex(a, na, col), vertex(b, nb, col), vertex(c, nc, col);
    vertex(a, na, col), vertex(c, nc, col), vertex(d, nd, col);
  }
  void flat_quad(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& n, Rgba col) {
    quad(a, b, c, d, n, n, n, n, col);
  }

  // Cylinder from a to b with hemispherical caps.
  void capsule(const Vec3& a, const Vec3& b, double r, Rgba col) {
    constexpr int kSlices = 20, kCapRings = 5;
    const Vec3 axis = b - a;
    const double len = std::sqrt(axis.dot(axis));
    const Vec3 w = len > 1e-9 ? Vec3((1.0 / len) * axis) : Vec3(0, 0, 1);
    const Vec3 u = unit_vector(w.cross(std::abs(w.y()) < 0.9 ? Vec3(0, 1, 0) : Vec3(1, 0, 0)));
    const Vec3 v = w.cross(u);
    // Rings from the pole below a to the pole above b; psi is the angle from -w.
    std::array<std::pair<double, Vec3>, 2 * kCapRings + 2> rings;
    for (int i = 0; i <= kCapRings; ++i) rings[i] = {0.5 * std::numbers::pi * i / kCapRings, a};
    for (int i = 0; i <= kCapRings; ++i)
      rings[kCapRings + 1 + i] = {0.5 * std::numbers::pi * (1.0 + double(i) / kCapRings), b};
    auto normal = [&](double psi, double phi) -> Vec3 {
      return -std::cos(psi) * w + std::sin(psi) * (std::cos(phi) * u + std::sin(phi) * v);
    };
    for (std::size_t i = 0; i + 1 < rings.size(); ++i) {
      const auto [p0, c0] = rings[i];
      const auto [p1, c1] = rings[i + 1];
      for (int j = 0; j < kSlices; ++j) {
        const double f0 = 2 * std::numbers::pi * j / kSlices, f1 = 2 * std::numbers::pi * (j + 1) / kSlices;
        const Vec3 n00 = normal(p0, f0), n01 = normal(p0, f1), n10 = normal(p1, f0), n11 = normal(p1, f1);
        quad(c0 + r * n00, c0 + r * n01, c1 + r * n11, c1 + r * n10, n00, n01, n11, n10, col);
      }
    }
  }

  // Half-disc of radius r about centre c in the x-z plane, flat side toward the knee
  // (direction (sin a, cos a)), extruded over y in [centre.y - t/2, centre.y + t/2].
  void foot(const Vec3& c, double r, double shank_angle, double t, Rgba col) {
    constexpr int kSegments = 28;
    const Vec3 up{std::sin(shank_angle), 0, std::cos(shank_angle)};
    const Vec3 side{std::cos(shank_angle), 0, -std::sin(shank_angle)};
    const Vec3 half{0, 0.5 * t, 0};
    auto rim = [&](int i) -> Vec3 {
      const double f = std::numbers::pi * i / kSegments;  // 0 and pi are the ends of the flat side
      return std::cos(f) * side - std::sin(f) * up;
    };
    for (int i = 0; i < kSegments; ++i) {
      const Vec3 n0 = rim(i), n1 = rim(i + 1);
      const Vec3 p0 = c + r * n0, p1 = c + r * n1;
      quad(p0 - half, p1 - half, p1 + half, p0 + half, n0, n1, n1, n0, col);  // the rolling arc
      for (double s : {-1.0, 1.0}) {                                          // the two faces
        const Vec3 n{0, s, 0}, o = s * half;
        vertex(c + o, n, col), vertex(p0 + o, n, col), vertex(p1 + o, n, col);
      }
    }
    const Vec3 e0 = c + r * side, e1 = c - r * side;
    flat_quad(e0 - half, e1 - half, e1 + half, e0 + half, up, col);
  }

  void box(const Vec3& c, const Vec3& h, Rgba col) {
    auto p = [&](double sx, double sy, double sz) {
      return Vec3{c.x() + sx * h.x(), c.y() + sy * h.y(), c.z() + sz * h.z()};
    };
    flat_quad(p(1, -1, -1), p(1, 1, -1), p(1, 1, 1), p(1, -1, 1), {1, 0, 0}, col);
    flat_quad(p(-1, -1, -1), p(-1, -1, 1), p(-1, 1, 1), p(-1, 1, -1), {-1, 0, 0}, col);
    flat_quad(p(-1, 1, -1), p(-1, 1, 1), p(1, 1, 1), p(1, 1, -1), {0, 1, 0}, col);
    flat_quad(p(-1, -1, -1), p(1, -1, -1), p(1, -1, 1), p(-1, -1, 1), {0, -1, 0}, col);
    flat_quad(p(-1, -1, 1), p(1, -1, 1), p(1, 1, 1), p(-1, 1, 1), {0, 0, 1}, col);
    flat_quad(p(-1, -1, -1), p(-1, 1, -1), p(1, 1, -1), p(1, -1, -1), {0, 0, -1}, col);
  }

 private:
  std::vector<float> data_;
};

void color(Rgba c) { glColor4f(c.r, c.g, c.b, c.a); }

void light(GLenum id, const Vec3& dir, float diffuse, float specular, Rgba tint) {
  const GLfloat pos[4] = {float(dir.x()), float(dir.y()), float(dir.z()), 0.0f};
  const GLfloat dif[4] = {diffuse * tint.r, diffuse * tint.g, diffuse * tint.b, 1};
  const GLfloat spec[4] = {specular, specular, specular, 1};
  const GLfloat none[4] = {0, 0, 0, 1};
  glLightfv(id, GL_POSITION, pos);
  glLightfv(id, GL_DIFFUSE, dif);
  glLightfv(id, GL_SPECULAR, spec);
  glLightfv(id, GL_AMBIENT, none);
  glEnable(id);
}

// Uploads a square single-channel image with its whole mipmap chain (GLU is not available).
void upload_mipmapped(GLenum format, std::vector<std::uint8_t> level, int size) {
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (int lod = 0;; ++lod) {
    glTexImage2D(GL_TEXTURE_2D, lod, format, size, size, 0, format, GL_UNSIGNED_BYTE, level.data());
    if (size == 1) break;
    const int half = size / 2;
    std::vector<std::uint8_t> next(std::size_t(half) * half);
    for (int y = 0; y < half; ++y)
      for (int x = 0; x < half; ++x) {
        const std::uint8_t* p = &level[std::size_t(2 * y) * size + 2 * x];
        next[std::size_t(y) * half + x] = std::uint8_t((p[0] + p[1] + p[size] + p[size + 1] + 2) / 4);
      }
    level = std::move(next);
    size = half;
  }
}

// One metre of ground: a grid line every 0.5 m, the whole metres stronger, with soft edges so
// the mipmaps fade the grid smoothly into the distance.
constexpr int kGroundTexels = 256;
std::vector<std::uint8_t> ground_tile() {
  auto coverage = [](double d, double half_width) {  // d and half_width in texels
    return std::clamp(half_width - d + 0.5, 0.0, 1.0);
  };
  std::vector<double> line(kGroundTexels);
  for (int i = 0; i < kGroundTexels; ++i) {
    const double c = i + 0.5;
    const double major = std::min(c, kGroundTexels - c), minor = std::abs(c - kGroundTexels / 2.0);
    line[i] = std::max(0.32 * coverage(major, 3.0), 0.2 * coverage(minor, 1.5));
  }
  std::vector<std::uint8_t> tile(std::size_t(kGroundTexels) * kGroundTexels);
  for (int y = 0; y < kGroundTexels; ++y)
    for (int x = 0; x < kGroundTexels; ++x)
      tile[std::size_t(y) * kGroundTexels + x] = std::uint8_t(std::lround(255 * (1.0 - std::max(line[x], line[y]))));
  return tile;
}

// Two box blurs in each direction approximate a Gaussian of the given radius.
void blur(std::vector<std::uint8_t>& img, int n, int radius) {
  std::vector<std::uint8_t> tmp(img.size());
  const int span = 2 * radius + 1;
  auto pass = [&](const std::uint8_t* in, std::uint8_t* out, std::ptrdiff_t step, std::ptrdiff_t line) {
    for (int l = 0; l < n; ++l) {
      const std::uint8_t* src = in + l * line;
      std::uint8_t* dst = out + l * line;
      int sum = 0;
      for (int i = -radius; i <= radius; ++i) sum += (i >= 0 && i < n) ? src[i * step] : 0;
      for (int i = 0; i < n; ++i) {
        dst[i * step] = std::uint8_t((sum + span / 2) / span);
        const int add = i + radius + 1, drop = i - radius;
        if (add < n) sum += src[add * step];
        if (drop >= 0) sum -= src[drop * step];
      }
    }
  };
  for (int k = 0; k < 2; ++k) {
    pass(img.data(), tmp.data(), 1, n);  // along rows
    pass(tmp.data(), img.data(), n, 1);  // along columns
  }
}

// Averages S x S blocks of the supersampled RGBA image; S is a template argument so the
// division compiles to a multiply. Alpha is forced opaque (blending leaves it below 1).
template <int S>
void box_filter(const std::uint8_t* in, int in_w, std::uint8_t* out, std::ptrdiff_t stride, int w, int h) {
  constexpr unsigned kArea = S * S;
  for (int y = 0; y < h; ++y) {
    std::uint8_t* o = out + std::ptrdiff_t(y) * stride;
    const std::uint8_t* row = in + std::size_t(y) * S * in_w * 4;
    for (int x = 0; x < w; ++x, o += 4) {
      unsigned r = 0, g = 0, b = 0;
      for (int dy = 0; dy < S; ++dy) {
        const std::uint8_t* p = row + (std::size_t(dy) * in_w + std::size_t(x) * S) * 4;
        for (int dx = 0; dx < S; ++dx, p += 4) r += p[0], g += p[1], b += p[2];
      }
      o[0] = std::uint8_t((r + kArea / 2) / kArea);
      o[1] = std::uint8_t((g + kArea / 2) / kArea);
      o[2] = std::uint8_t((b + kArea / 2) / kArea);
      o[3] = 255;
    }
  }
}

// Output pixels [x0, x1) x [y0, y1), rows counted from the top.
struct PixelBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x0 >= x1 || y0 >= y1; }
};

// Lays the supersampled layer (premultiplied RGBA, transparent where nothing was drawn) over the
// frame within `box`: out = layer + (1 - layer alpha) * out, each a mean over S x S samples.
// Where the layer covers every sample the result rounds as box_filter does, to the same bytes.
// `in` holds just the box's samples as glReadPixels returns them: bottom row first.
template <int S>
void composite(const std::uint8_t* in, PixelBox box, std::uint8_t* out, std::ptrdiff_t stride) {
  constexpr unsigned kFull = 255 * S * S;  // alpha sum of a fully covered pixel
  const std::size_t in_w = std::size_t(S) * (box.x1 - box.x0);
  for (int y = box.y0; y < box.y1; ++y) {
    std::uint8_t* o = out + std::ptrdiff_t(y) * stride + std::ptrdiff_t(box.x0) * 4;
    const std::uint8_t* row = in + std::size_t(S) * (box.y1 - 1 - y) * in_w * 4;
    for (int x = 0; x < box.x1 - box.x0; ++x, o += 4) {
      unsigned sum[4] = {0, 0, 0, 0};
      for (int dy = 0; dy < S; ++dy) {
        const std::uint8_t* p = row + (std::size_t(dy) * in_w + std::size_t(x) * S) * 4;
        for (int dx = 0; dx < S; ++dx, p += 4)
          for (int c = 0; c < 4; ++c) sum[c] += p[c];
      }
      if (sum[3] == 0) continue;  // nothing of the layer here
      for (int c = 0; c < 3; ++c) o[c] = std::uint8_t((255 * sum[c] + (kFull - sum[3]) * o[c] + kFull / 2) / kFull);
    }
  }
}

// The shadow is a blurred silhouette in a texture laid on the ground: kShadowTexels across
// 2 * kShadowHalf metres around the point below the hip.
constexpr int kShadowTexels = 256;
constexpr double kShadowHalf = 2.0;  // m
constexpr int kShadowBlur = 3;       // texels per box pass: about 6 cm of penumbra
constexpr float kShadowDarkness = 0.45f;

// Capsule links, extruded half-disc feet and the hip block, each leg on its own side.
void build_walker(Mesh& m, const WalkerPose& pose) {
  m.clear();
  for (int role : {0, 1}) {
    const LegPose& leg = pose.legs[role];
    const double y = Renderer3D::leg_y(role, pose.step);
    auto at = [&](Vec2 p) { return Vec3{p.x, y, p.z}; };
    const Rgba link = role == 0 ? kSupport : kSwing;
    m.capsule(at(leg.hip), at(leg.knee), 0.035, link);
    m.capsule(at(leg.knee), at(leg.foot_centre), 0.03, link);
    if (leg.foot_radius > 0.0)
      m.foot(at(leg.foot_centre), leg.foot_radius, leg.shank_angle, 0.05, role == 0 ? kSupportFoot : kSwingFoot);
  }
  const Vec2 hip = pose.legs[0].hip;
  m.box({hip.x, 0.0, hip.z}, {0.07, Renderer3D::kLegOffset + 0.05, 0.05}, kHip);
}

// A gradient from the horizon (where a level line of sight lands: the camera pitch above the
// view axis) up to the top; the fog below it has the horizon colour, so the end of the
// ground plane never shows.
void draw_sky() {
  const double horizon = horizon_ndc(kCamPitch, kFovY);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_LIGHTING);
  glDisable(GL_FOG);
  glDisable(GL_TEXTURE_2D);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glBegin(GL_QUADS);
  color(kHorizon);
  glVertex2d(-1, horizon), glVertex2d(1, horizon);
  color(kSkyTop);
  glVertex2d(1, 1), glVertex2d(-1, 1);
  glEnd();
}

void set_camera_and_lights(const Mat4& projection, const Mat4& view) {
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(projection.data());
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(view.data());

  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glEnable(GL_NORMALIZE);
  glShadeModel(GL_SMOOTH);
  glEnable(GL_LIGHTING);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
  const GLfloat ambient[4] = {0.28f, 0.29f, 0.32f, 1};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  light(GL_LIGHT0, kKeyLight, 0.80f, 0.35f, {1.0f, 0.97f, 0.92f, 1});
  light(GL_LIGHT1, kFillLight, 0.35f, 0.0f, {0.85f, 0.9f, 1.0f, 1});
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  const GLfloat spec[4] = {0.5f, 0.5f, 0.5f, 1};
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.0f);

  // Distance fog melts the far ground into the horizon.
  glEnable(GL_FOG);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  const GLfloat fog[4] = {kHorizon.r, kHorizon.g, kHorizon.b, 1};
  glFogfv(GL_FOG_COLOR, fog);
  glFogf(GL_FOG_START, float(kCamDistance + 4.0));
  glFogf(GL_FOG_END, float(kCamDistance + 26.0));
}

// The grid texture repeating every metre, on 2 m tiles because fixed-function fog and
// lighting are computed per vertex and one huge quad would be fogged all over. Texture
// coordinates count from a whole metre near the camera to keep them small.
void draw_ground(GLuint texture, double cam_x) {
  const double ox = std::floor(cam_x);
  constexpr int kReach = 30, kTile = 2;  // m
  glEnable(GL_TEXTURE_2D);
  glBindTexture(GL_TEXTURE_2D, texture);
  glNormal3f(0, 0, 1);
  color(kGround);
  glBegin(GL_QUADS);
  for (int i = -kReach; i < kReach; i += kTile)
    for (int j = -kReach; j < kReach; j += kTile)
      for (auto [di, dj] : {std::pair{0, 0}, {kTile, 0}, {kTile, kTile}, {0, kTile}}) {
        glTexCoord2i(i + di, j + dj);
        glVertex3d(ox + i + di, j + dj, 0);
      }
  glEnd();
}

// Decals are blended over the ground without writing depth. The alpha channel accumulates as
// "over" does, so on a transparent layer the colour comes out premultiplied (see composite).
void begin_decals() {
  glDisable(GL_LIGHTING);
  glDepthMask(GL_FALSE);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(-1.0f, -4.0f);
}
void end_decals() {
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
}

// The corners of a footprint, on that foot's side.
std::array<Vec3, 4> footprint_corners(const Footprint& f) {
  const double y = Renderer3D::leg_y(0, f.step);
  return {Vec3{f.x - 0.09, y - 0.035, 0}, Vec3{f.x + 0.09, y - 0.035, 0}, Vec3{f.x + 0.09, y + 0.035, 0},
          Vec3{f.x - 0.09, y + 0.035, 0}};
}

void draw_shadow_decal(GLuint shadow_texture, double shadow_x, double shadow_y) {
  begin_decals();
  glEnable(GL_TEXTURE_2D);
  glBindTexture(GL_TEXTURE_2D, shadow_texture);
  glColor4f(0.05f, 0.05f, 0.08f, kShadowDarkness);
  const double x0 = shadow_x - kShadowHalf, x1 = shadow_x + kShadowHalf;
  const double y0 = shadow_y - kShadowHalf, y1 = shadow_y + kShadowHalf;
  glBegin(GL_QUADS);
  glTexCoord2d(0, 0), glVertex3d(x0, y0, 0);
  glTexCoord2d(1, 0), glVertex3d(x1, y0, 0);
  glTexCoord2d(1, 1), glVertex3d(x1, y1, 0);
  glTexCoord2d(0, 1), glVertex3d(x0, y1, 0);
  glEnd();
  glBindTexture(GL_TEXTURE_2D, 0);
  glDisable(GL_TEXTURE_2D);
  end_decals();
}

// Where each support foot touched, up to sample `index`.
void draw_footprints(const std::vector<Footprint>& footprints, std::size_t index) {
  begin_decals();
  glColor4f(0.25f, 0.20f, 0.15f, 0.35f);
  glBegin(GL_QUADS);
  for (const Footprint& f : footprints) {
    if (f.first_sample > index) break;
    for (const Vec3& c : footprint_corners(f)) glVertex3d(c.x(), c.y(), c.z());
  }
  glEnd();
  end_decals();
}

// The output pixels that points seen through `view_projection` fall in, widened by a pixel for
// rounding; the whole frame if a point is not in front of the camera.
class PixelBounds {
 public:
  PixelBounds(const Mat4& view_projection, int width, int height)
      : m_(view_projection), width_(width), height_(height) {}
  void add(const Vec3& p) {
    const auto pixel = project_to_pixel(m_, p, width_, height_);
    if (!pixel) {
      behind_ = true;
      return;
    }
    const double x = pixel->x(), y = pixel->y();
    lo_x_ = std::min(lo_x_, x), hi_x_ = std::max(hi_x_, x);
    lo_y_ = std::min(lo_y_, y), hi_y_ = std::max(hi_y_, y);
  }
  PixelBox box() const {
    if (behind_) return {0, 0, width_, height_};
    if (lo_x_ > hi_x_) return {};
    auto clamp = [](double v, int n) { return int(std::clamp(v, 0.0, double(n))); };
    return {clamp(std::floor(lo_x_) - 1, width_), clamp(std::floor(lo_y_) - 1, height_),
            clamp(std::ceil(hi_x_) + 1, width_), clamp(std::ceil(hi_y_) + 1, height_)};
  }

 private:
  Mat4 m_;
  int width_, height_;
  bool behind_ = false;
  double lo_x_ = 1e300, hi_x_ = -1e300, lo_y_ = 1e300, hi_y_ = -1e300;
};

}  // namespace

struct Renderer3D::Gl {
  OSMesaContext ctx = nullptr;
  int w = 0, h = 0;  // of the OSMesa buffer: the scene's samples, at least the shadow texture's
  std::vector<std::uint8_t> pixels;
  std::vector<std::uint8_t> shadow;  // silhouette read back, then blurred
  Mesh walker;
  GLuint ground_tex = 0, shadow_tex = 0;
  // Edges mode's layer: a framebuffer object at the supersampled size, read back by the box.
  GLuint layer_fbo = 0, layer_rb[2] = {0, 0};
  std::vector<std::uint8_t> layer;

  Gl(int width, int height) : w(width), h(height), pixels(std::size_t(4) * width * height) {
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (!ctx) throw std::runtime_error("Renderer3D: OSMesa cannot create an RGBA context");
    make_current();

    glGenTextures(1, &ground_tex);
    glBindTexture(GL_TEXTURE_2D, ground_tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    upload_mipmapped(GL_LUMINANCE, ground_tile(), kGroundTexels);

    glGenTextures(1, &shadow_tex);
    glBindTexture(GL_TEXTURE_2D, shadow_tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glBindTexture(GL_TEXTURE_2D, 0);
  }
  ~Gl() {
    if (OSMesaMakeCurrent(ctx, pixels.data(), GL_UNSIGNED_BYTE, w, h)) {
      glDeleteTextures(1, &ground_tex);
      glDeleteTextures(1, &shadow_tex);
      glDeleteFramebuffers(1, &layer_fbo);
      glDeleteRenderbuffers(2, layer_rb);
    }
    OSMesaDestroyContext(ctx);
  }
  Gl(const Gl&) = delete;
  Gl& operator=(const Gl&) = delete;

  // Colour and depth at width x height samples (the context is current).
  void make_layer(int width, int height) {
    glGenRenderbuffers(2, layer_rb);
    glBindRenderbuffer(GL_RENDERBUFFER, layer_rb[0]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, layer_rb[1]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glGenFramebuffers(1, &layer_fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, layer_fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, layer_rb[0]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, layer_rb[1]);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (status != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("Renderer3D: OSMesa cannot render a " + std::to_string(width) + "x" +
                               std::to_string(height) + " layer (framebuffer status " + std::to_string(status) + ")");
  }

  void make_current() {
    if (!OSMesaMakeCurrent(ctx, pixels.data(), GL_UNSIGNED_BYTE, w, h))
      throw std::runtime_error("Renderer3D: OSMesa cannot render at " + std::to_string(w) + "x" + std::to_string(h));
    OSMesaPixelStore(OSMESA_Y_UP, 0);  // row 0 at the top, like the video frame
  }

  void draw_walker() const {
    glInterleavedArrays(GL_C4F_N3F_V3F, 0, walker.data());
    glDrawArrays(GL_TRIANGLES, 0, GLsizei(walker.vertices()));
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
  }

  // Renders the walker flattened along the key light into a corner of the frame, reads it back,
  // blurs it and keeps it as an alpha texture; the frame is cleared afterwards.
  void make_shadow(double cx, double cy) {
    glViewport(0, 0, kShadowTexels, kShadowTexels);
    glEnable(GL_SCISSOR_TEST);  // clears only what is read back
    glScissor(0, 0, kShadowTexels, kShadowTexels);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_LIGHTING);
    glDisable(GL_FOG);
    glDisable(GL_BLEND);
    glDisable(GL_TEXTURE_2D);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(ortho(cx - kShadowHalf, cx + kShadowHalf, cy - kShadowHalf, cy + kShadowHalf).data());
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixd(flatten_onto_ground(kKeyLight).data());
    glInterleavedArrays(GL_C4F_N3F_V3F, 0, walker.data());
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glColor4f(1, 1, 1, 1);
    glDrawArrays(GL_TRIANGLES, 0, GLsizei(walker.vertices()));
    glDisableClientState(GL_VERTEX_ARRAY);
    shadow.resize(std::size_t(kShadowTexels) * kShadowTexels);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, kShadowTexels, kShadowTexels, GL_ALPHA, GL_UNSIGNED_BYTE, shadow.data());
    blur(shadow, kShadowTexels, kShadowBlur);
    glBindTexture(GL_TEXTURE_2D, shadow_tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA, kShadowTexels, kShadowTexels, 0, GL_ALPHA, GL_UNSIGNED_BYTE,
                 shadow.data());
    glBindTexture(GL_TEXTURE_2D, 0);
  }
};

double Renderer3D::leg_y(int role, int step) { return ((step + role) & 1) ? kLegOffset : -kLegOffset; }

Renderer3D::Renderer3D(std::vector<AnimationSample> samples, int width, int height, int supersample, Supersampling mode)
    : samples_(std::move(samples)), width_(width), height_(height), supersample_(supersample), mode_(mode) {
  check_frame_sequence("Renderer3D", samples_.size(), width, height);
  if (supersample < 1 || supersample > 4 || std::max(width, height) * supersample > 8192)
    throw std::invalid_argument("Renderer3D: supersample " + std::to_string(supersample) +
                                " must be in [1, 4] with the supersampled size <= 8192");
  if (mode != Supersampling::Whole && mode != Supersampling::Edges)
    throw std::invalid_argument("Renderer3D: supersampling mode " + std::to_string(int(mode)) +
                                " is neither Whole nor Edges");
  camera_x_ = follow_camera(samples_);
  footprints_ = video::footprints(samples_);
  const bool edges = supersample > 1 && mode == Supersampling::Edges;
  const int scene_samples = edges ? 1 : supersample;
  gl_ = std::make_unique<Gl>(std::max(width * scene_samples, kShadowTexels),
                             std::max(height * scene_samples, kShadowTexels));
  if (edges) {
    gl_->make_layer(width * supersample, height * supersample);
    // One ground sample per pixel, taken from the mipmap level Whole's supersamples use and
    // blended between levels: against supersample-4 frames this comes closer than Whole at
    // supersample 2 does (45.0 vs 44.0 dB at 1280x720; the plain 1x lookup: 37.0).
    glBindTexture(GL_TEXTURE_2D, gl_->ground_tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, -float(std::log2(supersample)));
    glBindTexture(GL_TEXTURE_2D, 0);
  }
}

Renderer3D::~Renderer3D() = default;

void Renderer3D::render(std::size_t index, std::uint8_t* out_rgba, std::ptrdiff_t stride) {
  check_render_target("Renderer3D", index, samples_.size(), out_rgba, stride, width_);
  Gl& g = *gl_;
  g.make_current();
  const WalkerPose& pose = samples_[index].pose;
  build_walker(g.walker, pose);

  // Centred below the walker's middle along the key light, so the silhouette fits the texture.
  const Vec2 hip = pose.legs[0].hip;
  const double shadow_x = hip.x - kKeyLight.x() / kKeyLight.z() * 0.5 * hip.z;
  const double shadow_y = -kKeyLight.y() / kKeyLight.z() * 0.5 * hip.z;
  g.make_shadow(shadow_x, shadow_y);

  const Vec3 target{camera_x_[index] + 0.15, 0.0, 0.5};
  const Vec3 eye = orbit_eye(target, kCamDistance, kCamYaw, kCamPitch);
  const Mat4 projection = perspective(kFovY, double(width_) / height_, kNear, kFar);
  const Mat4 view = look_at(eye, target, {0, 0, 1});
  const bool edges = supersample_ > 1 && mode_ == Supersampling::Edges;

  // The frame occupies the top rows of the buffer (memory row 0, as OSMESA_Y_UP = 0 stores
  // it), which is larger than the frame only when the shadow texture needs more room. The
  // scissor keeps clears to the frame.
  const int scene_samples = edges ? 1 : supersample_;
  const int sw = scene_samples * width_, sh = scene_samples * height_;
  glViewport(0, g.h - sh, sw, sh);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, g.h - sh, sw, sh);
  glClearColor(kHorizon.r, kHorizon.g, kHorizon.b, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  draw_sky();
  set_camera_and_lights(projection, view);
  draw_ground(g.ground_tex, camera_x_[index]);
  draw_shadow_decal(g.shadow_tex, shadow_x, shadow_y);
  if (!edges) {
    draw_footprints(footprints_, index);
    glEnable(GL_LIGHTING);
    g.draw_walker();
  }
  glDisable(GL_SCISSOR_TEST);
  glFinish();

  switch (scene_samples) {
    case 1: box_filter<1>(g.pixels.data(), g.w, out_rgba, stride, width_, height_); break;
    case 2: box_filter<2>(g.pixels.data(), g.w, out_rgba, stride, width_, height_); break;
    case 3: box_filter<3>(g.pixels.data(), g.w, out_rgba, stride, width_, height_); break;
    default: box_filter<4>(g.pixels.data(), g.w, out_rgba, stride, width_, height_); break;
  }
  if (!edges) return;

  // The edge layer, supersampled on a transparent background within the box it can cover. The
  // ground is not drawn here; a clip plane hides what of the walker it would.
  PixelBounds bounds(projection * view, width_, height_);
  for (std::size_t v = 0; v < g.walker.vertices(); ++v) bounds.add(g.walker.position(v));
  for (const Footprint& f : footprints_) {
    if (f.first_sample > index) break;
    for (const Vec3& c : footprint_corners(f)) bounds.add(c);
  }
  const PixelBox box = bounds.box();
  if (box.empty()) return;
  const int S = supersample_, bw = S * (box.x1 - box.x0), bh = S * (box.y1 - box.y0);
  const int vh = S * height_;
  glBindFramebuffer(GL_FRAMEBUFFER, g.layer_fbo);
  glViewport(0, 0, S * width_, vh);
  glEnable(GL_SCISSOR_TEST);
  glScissor(S * box.x0, vh - S * box.y1, bw, bh);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  set_camera_and_lights(projection, view);
  glDisable(GL_TEXTURE_2D);
  draw_footprints(footprints_, index);
  glEnable(GL_LIGHTING);
  const GLdouble above_ground[4] = {0, 0, 1, 0};  // in world coordinates: the view is loaded
  glClipPlane(GL_CLIP_PLANE0, above_ground);
  glEnable(GL_CLIP_PLANE0);
  g.draw_walker();
  glDisable(GL_CLIP_PLANE0);
  glDisable(GL_SCISSOR_TEST);
  g.layer.resize(std::size_t(4) * bw * bh);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(S * box.x0, vh - S * box.y1, bw, bh, GL_RGBA, GL_UNSIGNED_BYTE, g.layer.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  switch (S) {
    case 2: composite<2>(g.layer.data(), box, out_rgba, stride); break;
    case 3: composite<3>(g.layer.data(), box, out_rgba, stride); break;
    default: composite<4>(g.layer.data(), box, out_rgba, stride); break;
  }
}

}  // namespace kneewalk::video
