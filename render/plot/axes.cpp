#include "plot/axes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "plot/cairo_util.hpp"
#include "plot/text.hpp"
#include "plot/ticks.hpp"

namespace kneewalk::plot {
namespace detail {

struct LegendEntry {
  std::string label;
  std::optional<SeriesStyle> series;  // line and/or marker sample
  std::optional<FillStyle> fill;      // patch sample
};

struct DrawContext {
  cairo_t* cr;
  const Transform& t;
  const TextRenderer& text;
  const Theme& theme;
  std::optional<Rect> label{};  // where the arrangement put this artist's label
};

// A label an artist asks to place: its point [pt] and how it may move.
struct LabelRequest {
  Point at;  // the anchor point, offset applied
  Point point;  // the point itself, before any offset
  std::string markup;
  TextStyle style;
};

class Artist {
 public:
  virtual ~Artist() = default;
  // Data extent along one axis, for autoscaling; none: does not take part.
  virtual std::optional<Range> extent(bool /*x_axis*/) const { return std::nullopt; }
  // Rasters define their own extent exactly; other extents get the axes' margin.
  virtual bool padded() const { return true; }
  virtual bool clipped() const { return true; }
  virtual std::optional<LegendEntry> legend() const { return std::nullopt; }
  // The data samples it draws [pt] with their half size, for legend placement.
  virtual void samples(const Transform& /*t*/, std::vector<Point>& /*at*/, std::vector<double>& /*radius*/) const {}
  // The line pieces it strokes [pt], for legend and label placement.
  virtual void lines(const Transform& /*t*/, std::vector<Segment>& /*out*/) const {}
  virtual std::optional<LabelRequest> label(const Transform& /*t*/) const { return std::nullopt; }
  virtual void draw(const DrawContext& dc) const = 0;
};

}  // namespace detail

namespace {

using detail::Artist;
using detail::DrawContext;
using detail::LabelRequest;
using detail::LegendEntry;
using detail::TextFont;
using detail::TextSize;

std::optional<Range> finite_range(std::span<const double> v) {
  std::optional<Range> r;
  for (double d : v) {
    if (!std::isfinite(d)) continue;
    if (!r) r = Range{d, d};
    r->lo = std::min(r->lo, d);
    r->hi = std::max(r->hi, d);
  }
  return r;
}

std::optional<Range> merge(std::optional<Range> a, std::optional<Range> b) {
  if (!a) return b;
  if (!b) return a;
  return Range{std::min(a->lo, b->lo), std::max(a->hi, b->hi)};
}

Range checked_range(double lo, double hi, const char* what) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi))
    throw std::invalid_argument(std::string("kneewalk::plot: ") + what + " needs finite lo < hi");
  return {lo, hi};
}

void check_same_length(std::size_t a, std::size_t b, const char* what) {
  if (a != b)
    throw std::invalid_argument(std::string("kneewalk::plot: ") + what + ": coordinate arrays differ in length (" +
                                std::to_string(a) + " vs " + std::to_string(b) + ")");
}

std::string checked_markup(std::string markup) {
  detail::check_markup(markup);
  return markup;
}

class Series final : public Artist {
 public:
  Series(std::span<const double> x, std::span<const double> y, SeriesStyle s)
      : x_(x.begin(), x.end()), y_(y.begin(), y.end()), s_(std::move(s)) {}
  std::optional<Range> extent(bool x_axis) const override { return finite_range(x_axis ? x_ : y_); }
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
        if (std::isfinite(x_[i - 1] + y_[i - 1] + x_[i] + y_[i])) out.push_back({t(x_[i - 1], y_[i - 1]), t(x_[i], y_[i])});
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
  std::optional<Range> extent(bool x_axis) const override {
    if (x_axis == horizontal_) return std::nullopt;
    return Range{v_, v_};
  }
  std::optional<LegendEntry> legend() const override {
    if (s_.label.empty()) return std::nullopt;
    return LegendEntry{s_.label, s_, std::nullopt};
  }
  void draw(const DrawContext& dc) const override {
    const Range& xl = dc.t.xlim();
    const Range& yl = dc.t.ylim();
    const Point a = horizontal_ ? dc.t(xl.lo, v_) : dc.t(v_, yl.lo);
    const Point b = horizontal_ ? dc.t(xl.hi, v_) : dc.t(v_, yl.hi);
    cairo_move_to(dc.cr, a.x, a.y);
    cairo_line_to(dc.cr, b.x, b.y);
    detail::set_line(dc.cr, s_.line, s_.width);
    detail::set_color(dc.cr, *s_.color);
    cairo_stroke(dc.cr);
  }
  void lines(const Transform& t, std::vector<Segment>& out) const override {
    const Range& xl = t.xlim();
    const Range& yl = t.ylim();
    out.push_back(horizontal_ ? Segment{t(xl.lo, v_), t(xl.hi, v_)} : Segment{t(v_, yl.lo), t(v_, yl.hi)});
  }

 private:
  double v_;
  bool horizontal_;
  SeriesStyle s_;
};

class Fill final : public Artist {
 public:
  Fill(std::vector<double> x, std::vector<double> y, FillStyle s) : x_(std::move(x)), y_(std::move(y)), s_(std::move(s)) {}
  std::optional<Range> extent(bool x_axis) const override { return finite_range(x_axis ? x_ : y_); }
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
    paint(dc.cr, s_);
  }
  void lines(const Transform& t, std::vector<Segment>& out) const override {
    if (!s_.edge || x_.empty()) return;
    for (std::size_t i = 0; i < x_.size(); ++i) {
      const std::size_t j = (i + 1) % x_.size();
      if (std::isfinite(x_[i] + y_[i] + x_[j] + y_[j])) out.push_back({t(x_[i], y_[i]), t(x_[j], y_[j])});
    }
  }
  // Shared with the legend's patch sample: fill the current path, then outline it.
  static void paint(cairo_t* cr, const FillStyle& s) {
    detail::set_color(cr, s.color->with_alpha(s.color->a * s.opacity));
    if (!s.edge) {
      cairo_fill(cr);
      return;
    }
    cairo_fill_preserve(cr);
    detail::set_line(cr, LineStyle::Solid, s.edge_width);
    detail::set_color(cr, *s.edge);
    cairo_stroke(cr);
  }

 private:
  std::vector<double> x_, y_;
  FillStyle s_;
};

class Image final : public Artist {
 public:
  Image(const Raster& r, Range x, Range y) : x_(x), y_(y) {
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
  std::optional<Range> extent(bool x_axis) const override { return x_axis ? x_ : y_; }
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
  Range x_, y_;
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
    dc.text.draw(markup_, font(dc.theme, s_), {dc.label->x, dc.label->y}, Anchor::TopLeft, s_.color);
  }
  static TextFont font(const Theme& theme, const TextStyle& s) {
    return {theme.font_family, s.size > 0.0 ? s.size : theme.font_size, s.bold};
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
    const TextFont font = Text::font(dc.theme, s_);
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
  std::optional<Range> extent(bool x_axis) const override {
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

// Ticks for one axis: the densest nice set whose labels do not collide.
std::vector<double> pick_ticks(const std::optional<std::vector<double>>& manual, Range r, double length,
                               bool horizontal, const detail::TextRenderer& text, const TextFont& font,
                               TickLabels& labels) {
  std::vector<double> ticks;
  if (manual) {
    const double tol = 1e-9 * r.span();
    for (double v : *manual)
      if (v >= r.lo - tol && v <= r.hi + tol) ticks.push_back(v);
    labels = format_ticks(ticks);
    return ticks;
  }
  const double em = font.size;
  int n = std::clamp(static_cast<int>(length / (horizontal ? 4.5 * em : 2.5 * em)) + 1, 2, 10);
  for (;;) {
    ticks = nice_ticks(r.lo, r.hi, n);
    labels = format_ticks(ticks);
    if (ticks.size() < 2 || n <= 2) return ticks;
    double need = 0.0;
    for (const std::string& l : labels.text) {
      const TextSize s = text.measure(l, font);
      need = std::max(need, horizontal ? s.w : s.h);
    }
    need += horizontal ? em : 0.3 * em;
    if ((ticks[1] - ticks[0]) * length / r.span() >= need) return ticks;
    n = static_cast<int>(ticks.size()) - 1;
  }
}

TextSize max_size(const std::vector<std::string>& labels, const detail::TextRenderer& text, const TextFont& font) {
  TextSize m;
  for (const std::string& l : labels) {
    const TextSize s = text.measure(l, font);
    m.w = std::max(m.w, s.w);
    m.h = std::max(m.h, s.h);
  }
  return m;
}

// The part of a segment inside a rectangle, if any.
std::optional<Segment> clip(const Segment& s, const Rect& r) {
  const auto t = clip_interval(s, r, false);
  if (!t) return std::nullopt;
  const double dx = s.b.x - s.a.x, dy = s.b.y - s.a.y;
  return Segment{{s.a.x + t->first * dx, s.a.y + t->first * dy}, {s.a.x + t->second * dx, s.a.y + t->second * dy}};
}

bool within(const Point& p, const Rect& r) { return p.x >= r.x && p.x <= r.right() && p.y >= r.y && p.y <= r.bottom(); }

// The compass places round a point, anticlockwise from east, as the anchors that put a text there.
constexpr Anchor kRing[8] = {Anchor::Left,  Anchor::BottomLeft, Anchor::Bottom, Anchor::BottomRight,
                             Anchor::Right, Anchor::TopRight,   Anchor::Top,    Anchor::TopLeft};

// Candidate places for an avoiding label: its own anchor first, then the others nearest it first.
std::vector<Anchor> ring_from(Anchor preferred) {
  std::vector<Anchor> out;
  const auto it = std::find(std::begin(kRing), std::end(kRing), preferred);
  if (it == std::end(kRing)) {
    out.push_back(Anchor::Center);
    out.insert(out.end(), std::begin(kRing), std::end(kRing));
    return out;
  }
  const int k = static_cast<int>(it - std::begin(kRing));
  out.push_back(preferred);
  for (int d = 1; d <= 4; ++d) {
    out.push_back(kRing[(k + d) % 8]);
    if (d < 4) out.push_back(kRing[(k + 8 - d) % 8]);
  }
  return out;
}

// Width of a legend's samples [pt]: long enough for a full dash-dot period when a line is shown,
// a marker's room when only markers and patches are.
double legend_sample(bool lines, double em) { return lines ? 2.5 * em : 1.5 * em; }

// Legend places tried by LegendLoc::Best, in matplotlib's order: (x, y) fractions of the free room.
constexpr Point kLegendPlaces[9] = {{1, 0}, {0, 0}, {0, 1}, {1, 1}, {1, 0.5}, {0, 0.5}, {0.5, 1}, {0.5, 0}, {0.5, 0.5}};

Point pinned_place(LegendLoc loc) {
  switch (loc) {
    case LegendLoc::UpperLeft: return {0, 0};
    case LegendLoc::LowerLeft: return {0, 1};
    case LegendLoc::LowerRight: return {1, 1};
    default: return {1, 0};
  }
}

}  // namespace

Axes::Axes() = default;
Axes::~Axes() = default;

Axes& Axes::set_xlim(double lo, double hi) {
  x_.limits = checked_range(lo, hi, "set_xlim");
  return *this;
}
Axes& Axes::set_ylim(double lo, double hi) {
  y_.limits = checked_range(lo, hi, "set_ylim");
  return *this;
}
Axes& Axes::set_margin(double fraction) {
  if (!(fraction >= 0.0 && fraction < 1.0)) throw std::invalid_argument("kneewalk::plot: set_margin needs 0 <= fraction < 1");
  margin_ = fraction;
  return *this;
}
Axes& Axes::set_xlabel(std::string markup) {
  x_.label = checked_markup(std::move(markup));
  return *this;
}
Axes& Axes::set_ylabel(std::string markup) {
  y_.label = checked_markup(std::move(markup));
  return *this;
}
Axes& Axes::set_title(std::string markup) {
  title_ = checked_markup(std::move(markup));
  return *this;
}
Axes& Axes::set_caption(std::string markup) {
  caption_ = checked_markup(std::move(markup));
  return *this;
}
Axes& Axes::set_xticks(std::vector<double> ticks) {
  x_.ticks = std::move(ticks);
  return *this;
}
Axes& Axes::set_yticks(std::vector<double> ticks) {
  y_.ticks = std::move(ticks);
  return *this;
}
Axes& Axes::show_xaxis(bool on) {
  x_.visible = on;
  return *this;
}
Axes& Axes::show_yaxis(bool on) {
  y_.visible = on;
  return *this;
}
Axes& Axes::set_grid(bool on) {
  grid_ = on;
  return *this;
}
Axes& Axes::set_frame(Frame frame) {
  frame_ = frame;
  return *this;
}
Axes& Axes::set_equal_aspect(bool on, Anchor anchor) {
  equal_aspect_ = on;
  aspect_anchor_ = anchor;
  return *this;
}
Axes& Axes::legend(LegendLoc loc) {
  legend_ = loc;
  return *this;
}

Color Axes::next_color() { return palette::cycle[colors_used_++ % palette::cycle.size()]; }

void Axes::add(std::unique_ptr<Artist> artist) { artists_.push_back(std::move(artist)); }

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

void Axes::image(const Raster& raster, Range x, Range y) {
  add(std::make_unique<Image>(raster, checked_range(x.lo, x.hi, "image x"), checked_range(y.lo, y.hi, "image y")));
}

void Axes::text(double x, double y, std::string markup, TextStyle style) {
  add(std::make_unique<Text>(Point{x, y}, checked_markup(std::move(markup)), style));
}

void Axes::annotate(std::string markup, Point text_at, Point target, TextStyle style, ArrowStyle arrow) {
  add(std::make_unique<Annotation>(checked_markup(std::move(markup)), text_at, target, style, arrow));
}

void Axes::custom(DrawFn draw, std::optional<DataBox> extent, LinesFn lines) {
  if (!draw) throw std::invalid_argument("kneewalk::plot: custom needs a draw function");
  add(std::make_unique<Custom>(std::move(draw), extent, std::move(lines)));
}

Range Axes::auto_range(bool x_axis) const {
  std::optional<Range> padded, tight;
  for (const auto& a : artists_) {
    std::optional<Range>& into = a->padded() ? padded : tight;
    into = merge(into, a->extent(x_axis));
  }
  if (!padded && !tight) return {0.0, 1.0};
  if (padded) {
    const double span = padded->span();
    // A single value gets a window around it instead of a zero-width axis.
    const double pad = span > 0 ? margin_ * span : (padded->lo != 0 ? 0.05 * std::abs(padded->lo) : 0.5);
    padded = Range{padded->lo - pad, padded->hi + pad};
  }
  return *merge(padded, tight);
}

Axes::Scale Axes::resolve(const Rect& area, const detail::TextRenderer& text, const Theme& theme) const {
  Range xr = x_.limits.value_or(auto_range(true));
  Range yr = y_.limits.value_or(auto_range(false));
  if (equal_aspect_ && area.w > 0 && area.h > 0) {
    const double s = std::min(area.w / xr.span(), area.h / yr.span());  // pt per data unit
    // keep < 0: the lower limit stays; > 0: the upper; 0: centred.
    auto grow = [](Range r, double span, int keep) {
      if (keep < 0) return Range{r.lo, r.lo + span};
      if (keep > 0) return Range{r.hi - span, r.hi};
      const double c = 0.5 * (r.lo + r.hi);
      return Range{c - 0.5 * span, c + 0.5 * span};
    };
    const Anchor a = aspect_anchor_;
    const int keep_x = (a == Anchor::TopLeft || a == Anchor::Left || a == Anchor::BottomLeft)      ? -1
                       : (a == Anchor::TopRight || a == Anchor::Right || a == Anchor::BottomRight) ? 1
                                                                                                    : 0;
    const int keep_y = (a == Anchor::BottomLeft || a == Anchor::Bottom || a == Anchor::BottomRight) ? -1
                       : (a == Anchor::TopLeft || a == Anchor::Top || a == Anchor::TopRight)        ? 1
                                                                                                     : 0;
    xr = grow(xr, area.w / s, keep_x);
    yr = grow(yr, area.h / s, keep_y);
  }
  Scale sc;
  sc.transform = Transform(area, xr, yr);
  const TextFont font{theme.font_family, theme.tick_font_size};
  TickLabels xl, yl;
  sc.xticks = pick_ticks(x_.ticks, xr, area.w, true, text, font, xl);
  sc.yticks = pick_ticks(y_.ticks, yr, area.h, false, text, font, yl);
  sc.xlabels = std::move(xl.text);
  sc.ylabels = std::move(yl.text);
  sc.xmultiplier = std::move(xl.multiplier);
  sc.ymultiplier = std::move(yl.multiplier);
  return sc;
}

Axes::Insets Axes::insets(const Scale& sc, const detail::TextRenderer& text, const Theme& theme) const {
  const Transform& t = sc.transform;
  const TextFont tick_font{theme.font_family, theme.tick_font_size};
  const TextFont label_font{theme.font_family, theme.font_size};
  Insets in;
  if (y_.visible) {
    const TextSize m = max_size(sc.ylabels, text, tick_font);
    in.left = theme.tick_length + theme.pad + m.w;
    if (!y_.label.empty()) in.left += theme.pad + text.measure(y_.label, label_font).h;
    if (!sc.ymultiplier.empty()) in.top = text.measure(sc.ymultiplier, tick_font).h + theme.pad;
    // End labels are centred on their ticks and may stick out past the frame.
    if (!sc.yticks.empty()) {
      in.top = std::max(in.top, m.h / 2 - (t.ylim().hi - sc.yticks.back()) * t.scale_y());
      in.bottom = std::max(in.bottom, m.h / 2 - (sc.yticks.front() - t.ylim().lo) * t.scale_y());
    }
  }
  if (x_.visible) {
    const TextSize m = max_size(sc.xlabels, text, tick_font);
    double bottom = theme.tick_length + theme.pad + m.h;
    const double label_h = x_.label.empty() ? 0.0 : text.measure(x_.label, label_font).h;
    const double mult_h = sc.xmultiplier.empty() ? 0.0 : text.measure(sc.xmultiplier, tick_font).h;
    if (label_h > 0 || mult_h > 0) bottom += theme.pad + std::max(label_h, mult_h);
    in.bottom = std::max(in.bottom, bottom);
    if (!sc.xticks.empty()) {
      const double first = text.measure(sc.xlabels.front(), tick_font).w / 2;
      const double last = text.measure(sc.xlabels.back(), tick_font).w / 2;
      in.left = std::max(in.left, first - (sc.xticks.front() - t.xlim().lo) * t.scale_x());
      in.right = std::max(in.right, last - (t.xlim().hi - sc.xticks.back()) * t.scale_x());
    }
  }
  if (!title_.empty()) in.top = std::max(in.top, text.measure(title_, label_font).h + theme.pad);
  if (sc.legend_outside) in.right += legend_size(text, theme).first + 0.5 * theme.font_size;
  // Half of the frame line lies outside the plotting area.
  const double half = 0.5 * theme.frame_width;
  in.left += half;
  in.right += half;
  in.top += half;
  in.bottom += half;
  return in;
}

void Axes::draw(cairo_t* cr, const Scale& sc, const detail::TextRenderer& text, const Theme& theme) const {
  const Transform& t = sc.transform;
  const Rect& a = t.area();
  cairo_save(cr);
  if (grid_) {
    cairo_save(cr);
    cairo_rectangle(cr, a.x, a.y, a.w, a.h);
    cairo_clip(cr);
    for (double v : sc.xticks) {
      cairo_move_to(cr, t.to_x(v), a.y);
      cairo_line_to(cr, t.to_x(v), a.bottom());
    }
    for (double v : sc.yticks) {
      cairo_move_to(cr, a.x, t.to_y(v));
      cairo_line_to(cr, a.right(), t.to_y(v));
    }
    detail::set_line(cr, LineStyle::Solid, theme.grid_width);
    detail::set_color(cr, theme.grid_color);
    cairo_stroke(cr);
    cairo_restore(cr);
  }
  const Arranged placed = arrange(sc, text, theme);
  for (std::size_t i = 0; i < artists_.size(); ++i) {
    const auto& artist = artists_[i];
    cairo_save(cr);
    if (artist->clipped()) {
      cairo_rectangle(cr, a.x, a.y, a.w, a.h);
      cairo_clip(cr);
    }
    cairo_new_path(cr);
    artist->draw({cr, t, text, theme, placed.label_box[i]});
    cairo_restore(cr);
  }
  draw_axes(cr, sc, text, theme);
  if (placed.legend) draw_legend(cr, *placed.legend, text, theme);
  cairo_restore(cr);
}

Axes::Arranged Axes::arrange(const Scale& sc, const detail::TextRenderer& text, const Theme& theme) const {
  const Transform& t = sc.transform;
  const Rect& area = t.area();
  Arranged out;
  out.label_box.resize(artists_.size());
  // What is drawn where it can be seen: clipped artists only inside the plotting area.
  for (const auto& a : artists_) {
    std::vector<Segment> segs;
    a->lines(t, segs);
    for (const Segment& s : segs) {
      if (!a->clipped()) out.lines.push_back(s);
      else if (const auto c = clip(s, area)) out.lines.push_back(*c);
    }
    std::vector<Point> pts;
    std::vector<double> radius;
    a->samples(t, pts, radius);
    for (std::size_t k = 0; k < pts.size(); ++k)
      if (!a->clipped() || within(pts[k], area)) {
        out.samples.push_back(pts[k]);
        out.sample_radius.push_back(radius[k]);
      }
  }
  // Labels, in the order added: each avoiding one takes the first place crossing no line, no
  // earlier label and not the plotting area's edge, or else the place crossing the fewest.
  constexpr double kClear = 0.5;  // [pt] kept between a label and a line
  std::vector<Rect> labels;
  for (std::size_t i = 0; i < artists_.size(); ++i) {
    const auto req = artists_[i]->label(t);
    if (!req) continue;
    const TextSize size = text.measure(req->markup, Text::font(theme, req->style));
    auto box_at = [&](Point at, Anchor an) {
      const Point off = detail::anchor_offset(an, size);
      return Rect{at.x + off.x, at.y + off.y, size.w, size.h};
    };
    Rect best = box_at(req->at, req->style.anchor);
    if (req->style.avoid) {
      auto badness = [&](const Rect& box) {
        const Rect near = inflated(box, kClear);
        int bad = 0;
        for (const Segment& s : out.lines) bad += crosses(s, near);
        for (const Rect& l : labels) bad += l.overlaps(near);
        if (!area.contains(box) && area.overlaps(box)) ++bad;  // across the frame
        return bad;
      };
      int least = std::numeric_limits<int>::max();
      for (int m = 1; m <= 3 && least > 0; ++m)
        for (Anchor an : ring_from(req->style.anchor)) {
          const Point g = anchor_gap(an, m * req->style.gap);
          const Rect box = box_at({req->point.x + g.x, req->point.y + g.y}, an);
          const int bad = badness(box);
          if (bad < least) least = bad, best = box;
          if (least == 0) break;
        }
    }
    out.label_box[i] = best;
    labels.push_back(best);
  }
  if (!legend_) return out;
  const auto [w, h] = legend_size(text, theme);
  if (w <= 0) return out;
  const double inset = 0.5 * theme.font_size;
  auto box_at = [&](Point f) {
    return Rect{area.x + inset + f.x * (area.w - 2 * inset - w), area.y + inset + f.y * (area.h - 2 * inset - h), w, h};
  };
  auto badness = [&](const Rect& box) {
    int bad = 0;
    for (std::size_t k = 0; k < out.samples.size(); ++k) bad += inside(out.samples[k], inflated(box, out.sample_radius[k] + 1.0));
    for (const Segment& s : out.lines) bad += crosses(s, box);
    for (const Rect& l : labels) bad += l.overlaps(box);
    return bad;
  };
  if (sc.legend_outside) {
    out.legend = Rect{area.right() + inset, area.y, w, h};
  } else if (*legend_ == LegendLoc::Best) {
    // matplotlib's nine places first; then, before giving up on the inside, every place on a
    // grid of tenths of the free room (a gap between curves is as good as a corner).
    std::vector<Point> places(std::begin(kLegendPlaces), std::end(kLegendPlaces));
    for (int j = 0; j <= 10; ++j)
      for (int i = 10; i >= 0; --i) places.push_back({i / 10.0, j / 10.0});
    out.legend_badness = std::numeric_limits<int>::max();
    for (const Point& f : places) {
      const Rect box = box_at(f);
      const int bad = badness(box);
      if (bad < out.legend_badness) out.legend_badness = bad, out.legend = box;
      if (bad == 0) break;
    }
  } else {
    out.legend = box_at(pinned_place(*legend_));
  }
  return out;
}

bool Axes::legend_outside(const Scale& sc, const detail::TextRenderer& text, const Theme& theme) const {
  if (!legend_ || legend_size(text, theme).first <= 0) return false;
  if (*legend_ == LegendLoc::Outside) return true;
  if (*legend_ != LegendLoc::Best) return false;
  Scale inside_scale = sc;
  inside_scale.legend_outside = false;
  return arrange(inside_scale, text, theme).legend_badness > 0;
}

PanelGeometry Axes::geometry(const Scale& sc, const detail::TextRenderer& text, const Theme& theme) const {
  Arranged a = arrange(sc, text, theme);
  PanelGeometry g{sc.transform.area(), a.legend, std::move(a.samples), std::move(a.lines), {}, {}};
  for (std::size_t i = 0; i < artists_.size(); ++i)
    if (a.label_box[i]) {
      g.labels.push_back(*a.label_box[i]);
      g.label_text.push_back(artists_[i]->label(sc.transform)->markup);
    }
  return g;
}

void Axes::draw_axes(cairo_t* cr, const Scale& sc, const detail::TextRenderer& text, const Theme& theme) const {
  const Transform& t = sc.transform;
  const Rect& a = t.area();
  const TextFont tick_font{theme.font_family, theme.tick_font_size};
  const TextFont label_font{theme.font_family, theme.font_size};
  detail::set_color(cr, theme.frame_color);

  detail::set_line(cr, LineStyle::Solid, theme.frame_width);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
  if (frame_ == Frame::Box) {
    cairo_rectangle(cr, a.x, a.y, a.w, a.h);
  } else if (frame_ == Frame::Open) {
    // A spine only where its axis shows: a stick diagram keeps just the x axis.
    cairo_move_to(cr, a.x, y_.visible ? a.y : a.bottom());
    cairo_line_to(cr, a.x, a.bottom());
    if (x_.visible) cairo_line_to(cr, a.right(), a.bottom());
  }
  cairo_stroke(cr);

  detail::set_line(cr, LineStyle::Solid, theme.tick_width);
  const double gap = theme.tick_length + theme.pad;
  if (x_.visible) {
    for (double v : sc.xticks) {
      cairo_move_to(cr, t.to_x(v), a.bottom());
      cairo_rel_line_to(cr, 0, theme.tick_length);
    }
    cairo_stroke(cr);
    for (std::size_t i = 0; i < sc.xticks.size(); ++i)
      text.draw(sc.xlabels[i], tick_font, {t.to_x(sc.xticks[i]), a.bottom() + gap}, Anchor::Top, theme.frame_color);
    const double below = a.bottom() + gap + max_size(sc.xlabels, text, tick_font).h + theme.pad;
    if (!x_.label.empty())
      text.draw(x_.label, label_font, {a.x + a.w / 2, below}, Anchor::Top, theme.frame_color);
    // On the axis label's line, at the right end, as journals place it.
    if (!sc.xmultiplier.empty())
      text.draw(sc.xmultiplier, tick_font, {a.right(), below}, Anchor::TopRight, theme.frame_color);
  }
  if (y_.visible) {
    for (double v : sc.yticks) {
      cairo_move_to(cr, a.x, t.to_y(v));
      cairo_rel_line_to(cr, -theme.tick_length, 0);
    }
    cairo_stroke(cr);
    for (std::size_t i = 0; i < sc.yticks.size(); ++i)
      text.draw(sc.ylabels[i], tick_font, {a.x - gap, t.to_y(sc.yticks[i])}, Anchor::Right, theme.frame_color);
    if (!y_.label.empty()) {
      const double w = max_size(sc.ylabels, text, tick_font).w;
      // Rotated a quarter turn: the text's bottom edge faces the axis.
      text.draw(y_.label, label_font, {a.x - gap - w - theme.pad, a.y + a.h / 2}, Anchor::Bottom,
                theme.frame_color, std::numbers::pi / 2);
    }
    if (!sc.ymultiplier.empty())
      text.draw(sc.ymultiplier, tick_font, {a.x, a.y - theme.pad}, Anchor::BottomLeft, theme.frame_color);
  }
  if (!title_.empty())
    text.draw(title_, label_font, {a.x + a.w / 2, a.y - theme.pad}, Anchor::Bottom, theme.frame_color);
}

std::pair<double, double> Axes::legend_size(const detail::TextRenderer& text, const Theme& theme) const {
  const TextFont font{theme.font_family, theme.font_size};
  const double em = theme.font_size;
  const double pad = 0.4 * em;
  double text_w = 0.0, h = 2 * pad;
  bool any = false, lines = false;
  for (const auto& a : artists_) {
    const auto e = a->legend();
    if (!e) continue;
    any = true;
    lines = lines || (e->series && e->series->line != LineStyle::None);
    const TextSize s = text.measure(e->label, font);
    const double marker = e->series && e->series->marker != Marker::None ? e->series->marker_size + 1.0 : 0.0;
    h += std::max(s.h, marker);
    text_w = std::max(text_w, s.w);
  }
  if (!any) return {0.0, 0.0};
  return {pad + legend_sample(lines, em) + 0.5 * em + text_w + pad, h};
}

void Axes::draw_legend(cairo_t* cr, const Rect& box, const detail::TextRenderer& text, const Theme& theme) const {
  std::vector<LegendEntry> entries;
  for (const auto& a : artists_)
    if (auto e = a->legend()) entries.push_back(std::move(*e));
  if (entries.empty()) return;

  const TextFont font{theme.font_family, theme.font_size};
  const double em = theme.font_size;
  bool lines = false;
  for (const LegendEntry& e : entries) lines = lines || (e.series && e.series->line != LineStyle::None);
  const double sample = legend_sample(lines, em);
  const double gap = 0.5 * em;
  const double pad = 0.4 * em;
  std::vector<double> heights;
  for (const LegendEntry& e : entries) {
    const TextSize s = text.measure(e.label, font);
    const double marker = e.series && e.series->marker != Marker::None ? e.series->marker_size + 1.0 : 0.0;
    heights.push_back(std::max(s.h, marker));
  }
  const double x = box.x, y = box.y;

  cairo_rectangle(cr, x, y, box.w, box.h);
  detail::set_color(cr, palette::white.with_alpha(0.85));
  cairo_fill_preserve(cr);
  detail::set_line(cr, LineStyle::Solid, 0.4);
  detail::set_color(cr, palette::grey);
  cairo_stroke(cr);

  double row_top = y + pad;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const LegendEntry& e = entries[i];
    const double yc = row_top + heights[i] / 2;
    const double x0 = x + pad;
    if (e.series) {
      const SeriesStyle& s = *e.series;
      if (s.line != LineStyle::None) {
        cairo_move_to(cr, x0, yc);
        cairo_line_to(cr, x0 + sample, yc);
        detail::set_line(cr, s.line, s.width);
        detail::set_color(cr, *s.color);
        cairo_stroke(cr);
      }
      detail::draw_marker(cr, s.marker, {x0 + sample / 2, yc}, s.marker_size, *s.color, s.marker_filled);
    } else if (e.fill) {
      cairo_rectangle(cr, x0, yc - 0.35 * em, sample, 0.7 * em);
      Fill::paint(cr, *e.fill);
    }
    text.draw(e.label, font, {x0 + sample + gap, yc}, Anchor::Left, theme.frame_color);
    row_top += heights[i];
  }
}

}  // namespace kneewalk::plot
