#include "frame2d.hpp"

#include <cairo.h>
#include <pango/pangocairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>

#include "plot/text.hpp"

namespace kneewalk::video {
namespace {

struct Rgb {
  double r, g, b;
};
constexpr Rgb kSkyTop{0.82, 0.88, 0.94}, kSkyBottom{0.97, 0.98, 0.99};
constexpr Rgb kGroundTop{0.82, 0.77, 0.68}, kGroundBottom{0.72, 0.66, 0.56};
constexpr Rgb kGroundLine{0.36, 0.31, 0.25}, kInk{0.15, 0.17, 0.20}, kPaper{1.0, 1.0, 1.0};
constexpr Rgb kSupport{0.10, 0.30, 0.55}, kSupportFoot{0.47, 0.64, 0.84};
constexpr Rgb kSwing{0.86, 0.44, 0.11}, kSwingFoot{0.97, 0.74, 0.50};
constexpr Rgb kMass{0.17, 0.18, 0.21};
constexpr Rgb kEnergyTrace{0.15, 0.55, 0.33}, kTorqueTrace{0.52, 0.24, 0.62};

void set(cairo_t* cr, Rgb c, double alpha = 1.0) { cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha); }

double actuated(const AnimationSample& s) { return s.actuated; }
double energy_j(const AnimationSample& s) { return s.energy; }
double effort(const AnimationSample& s) { return s.effort; }

enum class Align { Left, Centre, Right };

}  // namespace

struct Renderer2D::Trace {
  const char* label;
  double (*value)(const AnimationSample&);
  Interval range;
  const char* format;  // printf format of one value, with its unit
  Rgb colour;
};

struct Renderer2D::Cairo {
  cairo_surface_t* surface = nullptr;
  cairo_t* cr = nullptr;
  PangoLayout* layout = nullptr;
  PangoFontDescription* font = nullptr;

  Cairo(int w, int h) {
    surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
    cr = cairo_create(surface);
    if (cairo_status(cr) != CAIRO_STATUS_SUCCESS)
      throw std::runtime_error(std::string("Renderer2D: cannot create a ") + std::to_string(w) + "x" +
                               std::to_string(h) + " Cairo surface: " + cairo_status_to_string(cairo_status(cr)));
    // The figures' font set-up (only the pinned DejaVu fonts, fixed font options), so the text
    // looks the same whatever the machine's fontconfig says. Sizes are absolute pixels, and
    // glyphs keep Pango's default of whole-pixel positions: a video has one resolution.
    PangoContext* ctx = pango_font_map_create_context(plot::detail::font_map());
    pango_cairo_update_context(cr, ctx);
    plot::detail::set_font_options(ctx);
    layout = pango_layout_new(ctx);
    g_object_unref(ctx);  // the layout holds it
    font = pango_font_description_from_string("DejaVu Sans");
  }
  ~Cairo() {
    pango_font_description_free(font);
    if (layout) g_object_unref(layout);
    cairo_destroy(cr);
    cairo_surface_destroy(surface);
  }

  // Draws `s` with its top edge at y; x is its left, centre or right according to `align`.
  void text(const std::string& s, double x, double y, double px, bool bold, Align align, Rgb c,
            double alpha = 1.0) const {
    pango_font_description_set_absolute_size(font, px * PANGO_SCALE);
    pango_font_description_set_weight(font, bold ? PANGO_WEIGHT_BOLD : PANGO_WEIGHT_NORMAL);
    pango_layout_set_font_description(layout, font);
    pango_layout_set_text(layout, s.c_str(), -1);
    PangoRectangle ink, logical;
    pango_layout_get_extents(layout, &ink, &logical);
    const double w = double(logical.width) / PANGO_SCALE;
    const double dx = align == Align::Left ? 0.0 : align == Align::Centre ? -0.5 * w : -w;
    cairo_move_to(cr, x + dx, y);
    set(cr, c, alpha);
    pango_cairo_show_layout(cr, layout);
  }
};

Renderer2D::Renderer2D(std::vector<AnimationSample> samples, int width, int height, TraceLabels labels)
    : samples_(std::move(samples)), labels_(std::move(labels)), width_(width), height_(height) {
  check_frame_sequence("Renderer2D", samples_.size(), width, height);
  camera_x_ = follow_camera(samples_);
  footprints_ = video::footprints(samples_);

  // Trace axes span the whole sequence, so they stay put while the traces scroll.
  auto range = [&](double (*f)(const AnimationSample&)) {
    double lo = f(samples_[0]), hi = lo;
    for (const auto& s : samples_) {
      lo = std::min(lo, f(s));
      hi = std::max(hi, f(s));
    }
    const double pad = hi > lo ? 0.08 * (hi - lo) : std::max(1e-3, 0.1 * std::abs(hi));
    return Interval{lo - pad, hi + pad};
  };
  actuated_ = range(actuated);
  energy_ = range(energy_j);
  effort_ = range(effort);

  // Everything scales with the frame; 1280x720 is the reference layout.
  unit_ = std::min(width / 1280.0, height / 720.0);
  metre_ = std::min(0.40 * height, 0.28 * width);
  ground_y_ = 0.80 * height;
  panel_ = {16 * unit_, 16 * unit_, 380 * unit_, 318 * unit_};
  // Centre the walker, but keep its feet clear of the panel on narrow frames.
  walker_x_ = std::max(0.5 * width, panel_[0] + panel_[2] + 0.8 * metre_);
  cairo_ = std::make_unique<Cairo>(width, height);
}

Renderer2D::~Renderer2D() = default;

std::array<double, 2> Renderer2D::to_pixel(std::size_t index, Vec2 p) const {
  return {walker_x_ + (p.x - camera_x_.at(index)) * metre_, ground_y_ - p.z * metre_};
}

void Renderer2D::draw_ground(std::size_t index) const {
  cairo_t* cr = cairo_->cr;
  const double u = unit_;
  cairo_pattern_t* sky = cairo_pattern_create_linear(0, 0, 0, ground_y_);
  cairo_pattern_add_color_stop_rgb(sky, 0, kSkyTop.r, kSkyTop.g, kSkyTop.b);
  cairo_pattern_add_color_stop_rgb(sky, 1, kSkyBottom.r, kSkyBottom.g, kSkyBottom.b);
  cairo_set_source(cr, sky);
  cairo_paint(cr);
  cairo_pattern_destroy(sky);

  cairo_pattern_t* earth = cairo_pattern_create_linear(0, ground_y_, 0, height_);
  cairo_pattern_add_color_stop_rgb(earth, 0, kGroundTop.r, kGroundTop.g, kGroundTop.b);
  cairo_pattern_add_color_stop_rgb(earth, 1, kGroundBottom.r, kGroundBottom.g, kGroundBottom.b);
  cairo_rectangle(cr, 0, ground_y_, width_, height_ - ground_y_);
  cairo_set_source(cr, earth);
  cairo_fill(cr);
  cairo_pattern_destroy(earth);

  // Past contact points, as dark smudges pressed into the ground.
  for (const Footprint& f : footprints_) {
    if (f.first_sample > index) break;
    const double sx = to_pixel(index, {f.x, 0.0})[0];
    const double rx = 0.08 * metre_;
    if (sx + rx < 0 || sx - rx > width_) continue;
    cairo_save(cr);
    cairo_translate(cr, sx, ground_y_ + 2.0 * u);
    cairo_scale(cr, rx, 4.0 * u);
    cairo_arc(cr, 0, 0, 1, 0, 2 * std::numbers::pi);
    cairo_restore(cr);
    set(cr, kGroundLine, 0.45);
    cairo_fill(cr);
  }

  cairo_set_line_width(cr, 2.0 * u);
  set(cr, kGroundLine);
  cairo_move_to(cr, 0, ground_y_);
  cairo_line_to(cr, width_, ground_y_);
  cairo_stroke(cr);

  // Distance marks every 0.5 m; whole metres get the longer tick.
  const double left = camera_x_[index] - walker_x_ / metre_;
  const double right = camera_x_[index] + (width_ - walker_x_) / metre_;
  cairo_set_line_width(cr, 1.5 * u);
  for (long m = long(std::floor(left / 0.5)) - 1; 0.5 * double(m) <= right + 0.5; ++m) {
    const double x = 0.5 * double(m);
    const double sx = to_pixel(index, {x, 0.0})[0];
    const bool whole = m % 2 == 0;
    cairo_move_to(cr, sx, ground_y_);
    cairo_line_to(cr, sx, ground_y_ + (whole ? 14.0 : 8.0) * u);
    cairo_stroke(cr);
    char label[32];
    std::snprintf(label, sizeof label, "%.1f m", x);
    cairo_->text(label, sx, ground_y_ + 17.0 * u, 13.0 * u, whole, Align::Centre, kGroundLine);
    set(cr, kGroundLine);
  }
}

void Renderer2D::draw_walker(std::size_t index) const {
  cairo_t* cr = cairo_->cr;
  const WalkerPose& pose = samples_[index].pose;
  const double u = unit_;
  auto px = [&](Vec2 p) { return to_pixel(index, p); };

  // Swing leg first so the support leg, which carries the walker, is in front.
  for (int role : {1, 0}) {
    const LegPose& leg = pose.legs[role];
    const Rgb link = role == 0 ? kSupport : kSwing;
    const Rgb foot = role == 0 ? kSupportFoot : kSwingFoot;
    if (leg.foot_radius > 0.0) {
      // (sin a, cos a) points from the foot centre to the knee; the arc bulges the other way,
      // which on screen (y down) is the direction (-sin a, cos a).
      const auto c = px(leg.foot_centre);
      const double toward_ground = std::atan2(std::cos(leg.shank_angle), -std::sin(leg.shank_angle));
      cairo_new_path(cr);
      cairo_arc(cr, c[0], c[1], leg.foot_radius * metre_, toward_ground - 0.5 * std::numbers::pi,
                toward_ground + 0.5 * std::numbers::pi);
      cairo_close_path(cr);
      set(cr, foot, 0.92);
      cairo_fill_preserve(cr);
      cairo_set_line_width(cr, 2.0 * u);
      cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
      set(cr, link);
      cairo_stroke(cr);
    }
    const auto hip = px(leg.hip), knee = px(leg.knee), sole = px(leg.foot_centre);
    cairo_move_to(cr, hip[0], hip[1]);
    cairo_line_to(cr, knee[0], knee[1]);
    cairo_line_to(cr, sole[0], sole[1]);
    cairo_set_line_width(cr, 0.045 * metre_);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    set(cr, link);
    cairo_stroke(cr);
    cairo_arc(cr, knee[0], knee[1], 0.013 * metre_, 0, 2 * std::numbers::pi);
    set(cr, kPaper);
    cairo_fill(cr);
  }

  // Area proportional to mass, so the discs compare the masses at a glance.
  for (const PointMass& m : pose.masses) {
    if (m.mass <= 0.0) continue;
    const auto c = px(m.pos);
    cairo_arc(cr, c[0], c[1], 0.03 * std::sqrt(m.mass) * metre_, 0, 2 * std::numbers::pi);
    set(cr, kMass);
    cairo_fill_preserve(cr);
    cairo_set_line_width(cr, 1.5 * u);
    set(cr, kPaper);
    cairo_stroke(cr);
  }
}

void Renderer2D::draw_trace(std::size_t index, double x, double y, double w, double h, const Trace& trace) const {
  cairo_t* cr = cairo_->cr;
  const double u = unit_;
  const AnimationSample& now = samples_[index];
  const auto [label, value, range, format, colour] = trace;

  char current[64];
  std::snprintf(current, sizeof current, format, value(now));
  cairo_->text(label, x, y, 14.0 * u, false, Align::Left, kInk);
  cairo_->text(current, x + w, y, 14.0 * u, true, Align::Right, colour);

  // The axis bounds sit right of the plot, where the trace cannot run over them.
  const double top = y + 20.0 * u, plot_h = h - 20.0 * u, plot_w = w - 54.0 * u;
  cairo_rectangle(cr, x, top, plot_w, plot_h);
  set(cr, kInk, 0.04);
  cairo_fill_preserve(cr);
  cairo_set_line_width(cr, 1.0 * u);
  set(cr, kInk, 0.25);
  cairo_stroke(cr);

  const double t_now = now.pose.t;
  auto sx = [&](double t) { return x + plot_w * (1.0 - (t_now - t) / kTraceWindowS); };
  auto sy = [&](double v) { return top + plot_h * (range.hi - v) / (range.hi - range.lo); };

  // Whole seconds scroll by as faint lines; zero is dashed when it is in range.
  set(cr, kInk, 0.12);
  for (double t = std::ceil(t_now - kTraceWindowS); t <= t_now; t += 1.0) {
    cairo_move_to(cr, sx(t), top);
    cairo_line_to(cr, sx(t), top + plot_h);
  }
  cairo_stroke(cr);
  if (range.lo < 0.0 && range.hi > 0.0) {
    const double dash = 4.0 * u;
    cairo_set_dash(cr, &dash, 1, 0);
    set(cr, kInk, 0.35);
    cairo_move_to(cr, x, sy(0.0));
    cairo_line_to(cr, x + plot_w, sy(0.0));
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
  }

  char bound[64];
  std::snprintf(bound, sizeof bound, format, range.hi);
  cairo_->text(bound, x + w, top, 10.0 * u, false, Align::Right, kInk, 0.6);
  std::snprintf(bound, sizeof bound, format, range.lo);
  cairo_->text(bound, x + w, top + plot_h - 12.0 * u, 10.0 * u, false, Align::Right, kInk, 0.6);

  cairo_save(cr);
  cairo_rectangle(cr, x, top, plot_w, plot_h);
  cairo_clip(cr);
  std::size_t first = index;
  while (first > 0 && samples_[first - 1].pose.t >= t_now - kTraceWindowS) --first;
  for (std::size_t j = first; j <= index; ++j) {
    const double px = sx(samples_[j].pose.t), py = sy(value(samples_[j]));
    if (j == first)
      cairo_move_to(cr, px, py);
    else
      cairo_line_to(cr, px, py);
  }
  cairo_set_line_width(cr, 2.0 * u);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  set(cr, colour);
  cairo_stroke(cr);
  cairo_arc(cr, sx(t_now), sy(value(now)), 3.5 * u, 0, 2 * std::numbers::pi);
  cairo_fill(cr);
  cairo_restore(cr);
}

void Renderer2D::draw_panel(std::size_t index) const {
  cairo_t* cr = cairo_->cr;
  const double u = unit_;
  const auto [x, y, w, h] = panel_;
  const double r = 10.0 * u;
  cairo_new_sub_path(cr);
  cairo_arc(cr, x + w - r, y + r, r, -0.5 * std::numbers::pi, 0);
  cairo_arc(cr, x + w - r, y + h - r, r, 0, 0.5 * std::numbers::pi);
  cairo_arc(cr, x + r, y + h - r, r, 0.5 * std::numbers::pi, std::numbers::pi);
  cairo_arc(cr, x + r, y + r, r, std::numbers::pi, 1.5 * std::numbers::pi);
  cairo_close_path(cr);
  set(cr, kPaper, 0.88);
  cairo_fill_preserve(cr);
  cairo_set_line_width(cr, 1.0 * u);
  set(cr, kInk, 0.25);
  cairo_stroke(cr);

  const AnimationSample& s = samples_[index];
  const double pad = 14.0 * u, left = x + pad, inner = w - 2 * pad;
  char line[64];
  std::snprintf(line, sizeof line, "t = %.2f s", s.pose.t);
  cairo_->text(line, left, y + pad, 22.0 * u, true, Align::Left, kInk);
  std::snprintf(line, sizeof line, "step %d", s.pose.step);
  cairo_->text(line, left + inner, y + pad, 22.0 * u, true, Align::Right, kInk);

  double cy = y + pad + 34.0 * u;
  double lx = left;
  for (int role : {0, 1}) {
    cairo_rectangle(cr, lx, cy + 2.0 * u, 22.0 * u, 12.0 * u);
    set(cr, role == 0 ? kSupport : kSwing);
    cairo_fill(cr);
    cairo_->text(role == 0 ? "support leg" : "swing leg", lx + 28.0 * u, cy, 14.0 * u, false, Align::Left, kInk);
    lx += 150.0 * u;
  }
  cy += 28.0 * u;

  const double axis_h = 16.0 * u;
  const double block = (y + h - pad - axis_h - cy) / 3.0;
  const double gap = 8.0 * u;
  const Trace traces[] = {
      {labels_.actuated.c_str(), actuated, actuated_, labels_.actuated_format.c_str(), kSwing},
      {"energy", energy_j, energy_, "%.2f J", kEnergyTrace},
      {labels_.effort.c_str(), effort, effort_, labels_.effort_format.c_str(), kTorqueTrace},
  };
  for (int i = 0; i < 3; ++i) draw_trace(index, left, cy + i * block, inner, block - gap, traces[i]);
  const double ay = cy + 3 * block - gap + 2.0 * u;
  char span[32];
  std::snprintf(span, sizeof span, "\u2212%g s", kTraceWindowS);
  cairo_->text(span, left, ay, 11.0 * u, false, Align::Left, kInk, 0.6);
  cairo_->text("now", left + inner - 54.0 * u, ay, 11.0 * u, false, Align::Right, kInk, 0.6);
}

void Renderer2D::render(std::size_t index, std::uint8_t* out_rgba, std::ptrdiff_t stride) {
  check_render_target("Renderer2D", index, samples_.size(), out_rgba, stride, width_);
  cairo_save(cairo_->cr);
  draw_ground(index);
  draw_walker(index);
  draw_panel(index);
  cairo_restore(cairo_->cr);
  cairo_surface_flush(cairo_->surface);

  // Cairo keeps native-endian premultiplied ARGB; everything drawn is on an opaque sky, so
  // un-premultiplying is unnecessary and only the byte order changes.
  const std::uint8_t* src = cairo_image_surface_get_data(cairo_->surface);
  const int src_stride = cairo_image_surface_get_stride(cairo_->surface);
  for (int y = 0; y < height_; ++y) {
    const auto* in = reinterpret_cast<const std::uint32_t*>(src + std::ptrdiff_t(y) * src_stride);
    std::uint8_t* out = out_rgba + std::ptrdiff_t(y) * stride;
    for (int x = 0; x < width_; ++x, out += 4) {
      const std::uint32_t p = in[x];
      out[0] = std::uint8_t(p >> 16);
      out[1] = std::uint8_t(p >> 8);
      out[2] = std::uint8_t(p);
      out[3] = std::uint8_t(p >> 24);
    }
  }
}

}  // namespace kneewalk::video
