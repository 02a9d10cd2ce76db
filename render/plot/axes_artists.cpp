// The artists an Axes draws (series, reference lines, fills, images, texts, annotations, custom
// drawings) and the Axes calls that add them. Each artist says what it takes up besides drawing
// itself: its data extent for autoscaling, the samples and line pieces a legend and an avoiding
// label keep clear of, and the label it asks to place; axes.cpp decides the order and the rest.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "plot/axes.hpp"
#include "plot/axes_internal.hpp"
#include "plot/cairo_util.hpp"
#include "plot/text.hpp"

namespace kneewalk::plot {
namespace detail {

TextFont label_font(const Theme& theme, const TextStyle& s) {
  return {theme.font_family, s.size > 0.0 ? s.size : theme.font_size, s.bold};
}

void paint_fill(cairo_t* cr, const FillStyle& s) {
  set_color(cr, s.color->with_alpha(s.color->a * s.opacity));
  if (!s.edge) {
    cairo_fill(cr);
    return;
  }
  cairo_fill_preserve(cr);
  set_line(cr, LineStyle::Solid, s.edge_width);
  set_color(cr, *s.edge);
  cairo_stroke(cr);
}

}  // namespace detail

namespace {

using detail::Artist;
using detail::DrawContext;
using detail::LabelRequest;
using detail::LegendEntry;
using detail::TextFont;
using detail::TextSize;

std::optional<Interval> finite_range(std::span<const double> v) {
  std::optional<Interval> r;
  for (double d : v) {
    if (!std::isfinite(d)) continue;
    if (!r) r = Interval{d, d};
    r->lo = std::min(r->lo, d);
    r->hi = std::max(r->hi, d);
  }
  return r;
}

void check_same_length(std::size_t a, std::size_t b, const char* what) {
  if (a != b)
    throw std::invalid_argument(std::string("kneewalk::plot: ") + what + ": coordinate arrays differ in length (" +
                                std::to_string(a) + " vs " + std::to_string(b) + ")");
}

class Series final : public Artist {
 public:
  Series(std::span<const double> x, std::span<const double> y, SeriesStyle s)
      : x_(x.begin(), x.end()), y_(y.begin(), y.end()), s_(std::move(s)) {}
  std::optional<Interval> extent(bool x_axis) const override { return finite_range(x_axis ? x_ : y_); }
  std::optional<LegendEntry> legend() const override {
    if (s_.label.empty()) return std::nullopt;
    return LegendEntry{s_.label, s_, std::nullopt};
  }
  void draw(const DrawContext& dc) const override {
    std::vector<Point> pts;
    pts.reserve(x_.size());
    for (std::size_t i = 0; i < x_.size(); ++i) pts.push_back(dc.t(x_[i], y_[i]));
    if (s_.line != LineStyle::None) {
      cairo_new_path(dc.cr);
      detail::polyline_path(dc.cr, pts);
      detail::set_line(dc.cr, s_.line, s_.width);
      detail::set_color(dc.cr, *s_.color);
      cairo_stroke(dc.cr);
    }
    for (const Point& p : pts) detail::draw_marker(dc.cr, s_.marker, p, s_.marker_size, *s_.color, s_.marker_filled);
  }
  void samples(const Transform& t, std::vector<Point>& at, std::vector<double>& radius) const override {
    const double r = s_.marker != Marker::None ? s_.marker_size / 2 : s_.width / 2;
    for (std::size_t i = 0; i < x_.size(); ++i) {
      if (!std::isfinite(x_[i]) || !std::isfinite(y_[i])) continue;
      at.push_back(t(x_[i], y_[i]));
      radius.push_back(r);
    }
  }
  void lines(const Transform& t, std::vector<Segment>& out) const override {
    if (s_.line != LineStyle::None)
      for (std::size_t i = 1; i < x_.size(); ++i)
        if (std::isfinite(x_[i - 1] + y_[i - 1] + x_[i] + y_[i]))
          out.push_back({t(x_[i - 1], y_[i - 1]), t(x_[i], y_[i])});
    // A marker is a small box of lines a label must not sit on.
    if (s_.marker == Marker::None) return;
    const double h = s_.marker_size / 2;
    for (std::size_t i = 0; i < x_.size(); ++i) {
      if (!std::isfinite(x_[i]) || !std::isfinite(y_[i])) continue;
      const Point c = t(x_[i], y_[i]);
      const Point q[4] = {{c.x - h, c.y - h}, {c.x + h, c.y - h}, {c.x + h, c.y + h}, {c.x - h, c.y + h}};
      for (int k = 0; k < 4; ++k) out.push_back({q[k], q[(k + 1) % 4]});
    }
  }

 private:
  std::vector<double> x_, y_;
  SeriesStyle s_;
};

class RefLine final : public Artist {
 public:
  RefLine(double v, bool horizontal, SeriesStyle s) : v_(v), horizontal_(horizontal), s_(std::move(s)) {}
  std::optional<Interval> extent(bool x_axis) const override {
    if (x_axis == horizontal_) return std::nullopt;
    return Interval{v_, v_};
  }
  std::optional<LegendEntry> legend() const override {
    if (s_.label.empty()) return std::nullopt;
    return LegendEntry{s_.label, s_, std::nullopt};
  }
  void draw(const DrawContext& dc) const override {
    const Interval& xl = dc.t.xlim();
    const Interval& yl = dc.t.ylim();
    const Point a = horizontal_ ? dc.t(xl.lo, v_) : dc.t(v_, yl.lo);
    const Point b = horizontal_ ? dc.t(xl.hi, v_) : dc.t(v_, yl.hi);
    cairo_move_to(dc.cr, a.x, a.y);
    cairo_line_to(dc.cr, b.x, b.y);
    detail::set_line(dc.cr, s_.line, s_.width);
    detail::set_color(dc.cr, *s_.color);
    cairo_stroke(dc.cr);
  }
  void lines(const Transform& t, std::vector<Segment>& out) const override {
    const Interval& xl = t.xlim();
    const Interval& yl = t.ylim();
    out.push_back(horizontal_ ? Segment{t(xl.lo, v_), t(xl.hi, v_)} : Segment{t(v_, yl.lo), t(v_, yl.hi)});
  }

 private:
  double v_;
  bool horizontal_;
  SeriesStyle s_;
};

class Fill final : public Artist {
 public:
  Fill(std::vector<double> x, std::vector<double> y, FillStyle s)
      : x_(std::move(x)), y_(std::move(y)), s_(std::move(s)) {}
  std::optional<Interval> extent(bool x_axis) const override { return finite_range(x_axis ? x_ : y_); }
  std::optional<LegendEntry> legend() const override {
    if (s_.label.empty()) return std::nullopt;
    return LegendEntry{s_.label, std::nullopt, s_};
  }
  void draw(const DrawContext& dc) const override {
    std::vector<Point> pts;
    for (std::size_t i = 0; i < x_.size(); ++i) pts.push_back(dc.t(x_[i], y_[i]));
    cairo_new_path(dc.cr);
    detail::polyline_path(dc.cr, pts);
    cairo_close_path(dc.cr);
    detail::paint_fill(dc.cr, s_);
  }
  void lines(const Transform& t, std::vector<Segment>& out) const override {
    if (!s_.edge || x_.empty()) return;
    for (std::size_t i = 0; i < x_.size(); ++i) {
      const std::size_t j = (i + 1) % x_.size();
      if (std::isfinite(x_[i] + y_[i] + x_[j] + y_[j])) out.push_back({t(x_[i], y_[i]), t(x_[j], y_[j])});
    }
  }

 private:
  std::vector<double> x_, y_;
  FillStyle s_;
};

class Image final : public Artist {
 public:
  Image(const Raster& r, Interval x, Interval y) : x_(x), y_(y) {
    if (r.width <= 0 || r.height <= 0 || (r.channels != 3 && r.channels != 4) ||
        r.pixels.size() != static_cast<std::size_t>(r.width) * r.height * r.channels)
      throw std::invalid_argument("kneewalk::plot: image: raster needs width*height*channels bytes, channels 3 or 4");
    surface_.reset(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, r.width, r.height));
    cairo_surface_flush(surface_.get());
    unsigned char* data = cairo_image_surface_get_data(surface_.get());
    const int stride = cairo_image_surface_get_stride(surface_.get());
    for (int row = 0; row < r.height; ++row) {
      const int src_row = r.top_row_first ? row : r.height - 1 - row;
      auto* out = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(row) * stride);
      for (int col = 0; col < r.width; ++col) {
        const std::uint8_t* p = &r.pixels[(static_cast<std::size_t>(src_row) * r.width + col) * r.channels];
        const std::uint32_t a = r.channels == 4 ? p[3] : 255;
        // Cairo wants premultiplied alpha in native-endian 32-bit words.
        auto pre = [a](std::uint8_t c) { return static_cast<std::uint32_t>((c * a + 127) / 255); };
        out[col] = (a << 24) | (pre(p[0]) << 16) | (pre(p[1]) << 8) | pre(p[2]);
      }
    }
    cairo_surface_mark_dirty(surface_.get());
  }
  std::optional<Interval> extent(bool x_axis) const override { return x_axis ? x_ : y_; }
  bool padded() const override { return false; }
  void draw(const DrawContext& dc) const override {
    const Point tl = dc.t(x_.lo, y_.hi);
    const Point br = dc.t(x_.hi, y_.lo);
    cairo_translate(dc.cr, tl.x, tl.y);
    cairo_scale(dc.cr, (br.x - tl.x) / cairo_image_surface_get_width(surface_.get()),
                (br.y - tl.y) / cairo_image_surface_get_height(surface_.get()));
    cairo_set_source_surface(dc.cr, surface_.get(), 0, 0);
    cairo_pattern_set_filter(cairo_get_source(dc.cr), CAIRO_FILTER_NEAREST);
    cairo_paint(dc.cr);
  }

 private:
  detail::SurfacePtr surface_;
  Interval x_, y_;
};

class Text final : public Artist {
 public:
  Text(Point at, std::string markup, TextStyle s) : at_(at), markup_(std::move(markup)), s_(s) {}
  bool clipped() const override { return false; }
  std::optional<LabelRequest> label(const Transform& t) const override {
    const Point p = t(at_.x, at_.y);
    return LabelRequest{{p.x + s_.offset.x, p.y + s_.offset.y}, p, markup_, s_};
  }
  void draw(const DrawContext& dc) const override {
    dc.text.draw(markup_, detail::label_font(dc.theme, s_), {dc.label->x, dc.label->y}, Anchor::TopLeft, s_.color);
  }

 private:
  Point at_;
  std::string markup_;
  TextStyle s_;
};

class Annotation final : public Artist {
 public:
  Annotation(std::string markup, Point at, Point target, TextStyle s, ArrowStyle a)
      : markup_(std::move(markup)), at_(at), target_(target), s_(s), a_(a) {}
  bool clipped() const override { return false; }
  std::optional<LabelRequest> label(const Transform& t) const override {
    const Point p = t(at_.x, at_.y);
    return LabelRequest{p, p, markup_, s_};
  }
  void draw(const DrawContext& dc) const override {
    const TextFont font = detail::label_font(dc.theme, s_);
    const Point q = dc.t(target_.x, target_.y);
    const Rect& box = *dc.label;
    dc.text.draw(markup_, font, {box.x, box.y}, Anchor::TopLeft, s_.color);
    const TextSize size{box.w, box.h};
    const Point c{box.x + size.w / 2, box.y + size.h / 2};
    const double dx = q.x - c.x;
    const double dy = q.y - c.y;
    const double len = std::hypot(dx, dy);
    // Where the ray from the box centre to the target leaves the box.
    const double inf = std::numeric_limits<double>::infinity();
    const double exit = std::min(dx != 0 ? size.w / 2 / std::abs(dx) : inf, dy != 0 ? size.h / 2 / std::abs(dy) : inf);
    if (len == 0 || exit * len + a_.gap + a_.head_length >= len) return;  // target (nearly) inside the box
    const Point u{dx / len, dy / len};
    const Point start{c.x + dx * exit + u.x * a_.gap, c.y + dy * exit + u.y * a_.gap};
    const Point base{q.x - u.x * a_.head_length, q.y - u.y * a_.head_length};
    cairo_move_to(dc.cr, start.x, start.y);
    cairo_line_to(dc.cr, base.x, base.y);
    detail::set_line(dc.cr, LineStyle::Solid, a_.width);
    detail::set_color(dc.cr, a_.color);
    cairo_stroke(dc.cr);
    const double hw = a_.head_width / 2;
    cairo_move_to(dc.cr, q.x, q.y);
    cairo_line_to(dc.cr, base.x - u.y * hw, base.y + u.x * hw);
    cairo_line_to(dc.cr, base.x + u.y * hw, base.y - u.x * hw);
    cairo_close_path(dc.cr);
    cairo_fill(dc.cr);
  }

 private:
  std::string markup_;
  Point at_, target_;
  TextStyle s_;
  ArrowStyle a_;
};

class Custom final : public Artist {
 public:
  Custom(DrawFn fn, std::optional<DataBox> box, LinesFn lines)
      : fn_(std::move(fn)), box_(box), lines_(std::move(lines)) {}
  void lines(const Transform& t, std::vector<Segment>& out) const override {
    if (!lines_) return;
    const std::vector<Segment> mine = lines_(t);
    out.insert(out.end(), mine.begin(), mine.end());
  }
  std::optional<Interval> extent(bool x_axis) const override {
    if (!box_) return std::nullopt;
    return x_axis ? box_->x : box_->y;
  }
  void draw(const DrawContext& dc) const override {
    // A predictable starting state, whatever the previous artist left.
    cairo_set_line_width(dc.cr, 1.0);
    cairo_set_source_rgb(dc.cr, 0, 0, 0);
    fn_(dc.cr, dc.t);
  }

 private:
  DrawFn fn_;
  std::optional<DataBox> box_;
  LinesFn lines_;
};

}  // namespace

void Axes::plot(std::span<const double> x, std::span<const double> y, SeriesStyle style) {
  check_same_length(x.size(), y.size(), "plot");
  detail::check_markup(style.label);
  if (!style.color) style.color = next_color();
  add(std::make_unique<Series>(x, y, std::move(style)));
}

void Axes::scatter(std::span<const double> x, std::span<const double> y, SeriesStyle style) {
  style.line = LineStyle::None;
  if (style.marker == Marker::None) style.marker = Marker::Circle;
  plot(x, y, std::move(style));
}

void Axes::axhline(double y, SeriesStyle style) {
  detail::check_markup(style.label);
  if (!style.color) style.color = palette::black;
  add(std::make_unique<RefLine>(y, true, std::move(style)));
}

void Axes::axvline(double x, SeriesStyle style) {
  detail::check_markup(style.label);
  if (!style.color) style.color = palette::black;
  add(std::make_unique<RefLine>(x, false, std::move(style)));
}

void Axes::fill_between(std::span<const double> x, std::span<const double> y1, std::span<const double> y2,
                        FillStyle style) {
  check_same_length(x.size(), y1.size(), "fill_between");
  check_same_length(x.size(), y2.size(), "fill_between");
  // Outline: along y1 forwards, back along y2.
  std::vector<double> px(x.begin(), x.end());
  std::vector<double> py(y1.begin(), y1.end());
  px.insert(px.end(), x.rbegin(), x.rend());
  py.insert(py.end(), y2.rbegin(), y2.rend());
  polygon(px, py, std::move(style));
}

void Axes::polygon(std::span<const double> x, std::span<const double> y, FillStyle style) {
  check_same_length(x.size(), y.size(), "polygon");
  detail::check_markup(style.label);
  if (!style.color) style.color = next_color();
  add(std::make_unique<Fill>(std::vector<double>(x.begin(), x.end()), std::vector<double>(y.begin(), y.end()),
                             std::move(style)));
}

void Axes::image(const Raster& raster, Interval x, Interval y) {
  add(std::make_unique<Image>(raster, detail::checked_range(x.lo, x.hi, "image x"),
                              detail::checked_range(y.lo, y.hi, "image y")));
}

void Axes::text(double x, double y, std::string markup, TextStyle style) {
  add(std::make_unique<Text>(Point{x, y}, detail::checked_markup(std::move(markup)), style));
}

void Axes::annotate(std::string markup, Point text_at, Point target, TextStyle style, ArrowStyle arrow) {
  add(std::make_unique<Annotation>(detail::checked_markup(std::move(markup)), text_at, target, style, arrow));
}

void Axes::custom(DrawFn draw, std::optional<DataBox> extent, LinesFn lines) {
  if (!draw) throw std::invalid_argument("kneewalk::plot: custom needs a draw function");
  add(std::make_unique<Custom>(std::move(draw), extent, std::move(lines)));
}

}  // namespace kneewalk::plot
