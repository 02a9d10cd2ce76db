// Figs. 1, 3, 5, 16: draws a schematic dataset (figures/schematic.hpp). Lengths come from the
// data in metres; line widths, arrowheads, hatching and label gaps are in points, so every
// schematic looks alike whatever its scale.
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <utility>

#include <nlohmann/json.hpp>

#include "draw/figure_render.hpp"
#include "spec/schematic.hpp"
#include "plot/cairo_util.hpp"

namespace kneewalk::figures {

namespace {

constexpr double kBody = 1.3;    // links, feet, ground [pt]
constexpr double kThin = 0.5;    // dimensions, angle arcs, arrows
constexpr double kGuide = 0.45;  // reference verticals
constexpr double kGap = 2.5;     // between a mark and its label
constexpr double kHead = 4.0;    // arrowhead length
constexpr double kHatch = 4.5;   // spacing and length of the hatching of ground and ceiling

struct Placement {
  plot::Anchor anchor;
  plot::Point offset;  // [pt], y down
};

// A compass place as a text anchor, held a gap clear of the anchor point.
Placement placement(const std::string& place) {
  static const std::pair<const char*, plot::Anchor> entries[] = {
      {"e", plot::Anchor::Left},         {"ne", plot::Anchor::BottomLeft}, {"n", plot::Anchor::Bottom},
      {"nw", plot::Anchor::BottomRight}, {"w", plot::Anchor::Right},       {"sw", plot::Anchor::TopRight},
      {"s", plot::Anchor::Top},          {"se", plot::Anchor::TopLeft},
  };
  for (const auto& [name, anchor] : entries)
    if (place == name) return {anchor, plot::anchor_gap(anchor, kGap)};
  return {plot::Anchor::Center, {0, 0}};
}

// The compass place of a direction (x right, z up).
std::string compass(double dx, double dz) {
  static const char* names[8] = {"e", "ne", "n", "nw", "w", "sw", "s", "se"};
  const double a = std::atan2(dz, dx);
  const int octant = static_cast<int>(std::lround(a / (std::numbers::pi / 4))) % 8;
  return names[(octant + 8) % 8];
}

Vec2 on_circle(Vec2 c, double r, double angle) {
  const Vec2 d = direction(angle);
  return {c.x + r * d.x, c.z + r * d.z};
}

std::vector<Vec2> arc_points(Vec2 c, double r, double from, double to) {
  const int n = std::max(8, static_cast<int>(std::ceil(std::abs(to - from) / 0.05)));
  std::vector<Vec2> pts;
  for (int i = 0; i <= n; ++i) pts.push_back(on_circle(c, r, from + (to - from) * i / n));
  return pts;
}

// Left normal of a -> b, unit.
Vec2 left_normal(Vec2 a, Vec2 b) {
  const double dx = b.x - a.x, dz = b.z - a.z, n = std::hypot(dx, dz);
  return {-dz / n, dx / n};
}

// Draws onto `cr` and/or records the line pieces drawn [pt] into `lines` (labels keep clear of
// them): one drawing code for the picture and for what the labels avoid.
struct Pen {
  cairo_t* cr = nullptr;
  std::vector<plot::Segment>* lines = nullptr;
  void record(const std::vector<plot::Point>& pts, bool closed = false) const {
    if (!lines) return;
    for (std::size_t i = 1; i < pts.size(); ++i) lines->push_back({pts[i - 1], pts[i]});
    if (closed && pts.size() > 2) lines->push_back({pts.back(), pts.front()});
  }
};

void stroke(const Pen& pen, const plot::Transform& t, const std::vector<Vec2>& pts, plot::LineStyle style, double width,
            const plot::Color& color = plot::palette::black) {
  std::vector<plot::Point> at;
  for (const Vec2& v : pts) at.push_back(t(v.x, v.z));
  pen.record(at);
  if (!pen.cr) return;
  cairo_t* cr = pen.cr;
  cairo_new_path(cr);
  for (const Vec2& v : pts) cairo_line_to(cr, t.to_x(v.x), t.to_y(v.z));
  plot::detail::set_line(cr, style, width);
  plot::detail::set_color(cr, color);
  cairo_stroke(cr);
}

// A filled arrowhead with its tip at `tip`, pointing along (dx, dy) in figure points.
void arrowhead(const Pen& pen, plot::Point tip, double dx, double dy) {
  const double n = std::hypot(dx, dy);
  if (n == 0.0) return;
  dx /= n, dy /= n;
  const double w = 0.38 * kHead;
  const plot::Point b{tip.x - kHead * dx - w * dy, tip.y - kHead * dy + w * dx};
  const plot::Point c{tip.x - kHead * dx + w * dy, tip.y - kHead * dy - w * dx};
  pen.record({tip, b, c}, true);
  if (!pen.cr) return;
  cairo_t* cr = pen.cr;
  cairo_new_path(cr);
  cairo_move_to(cr, tip.x, tip.y);
  cairo_line_to(cr, b.x, b.y);
  cairo_line_to(cr, c.x, c.y);
  cairo_close_path(cr);
  plot::detail::set_color(cr, plot::palette::black);
  cairo_fill(cr);
}

// Arrowhead at the end of a data-space polyline, along its last piece (in figure points).
void arrow_end(const Pen& pen, const plot::Transform& t, Vec2 before, Vec2 tip) {
  const plot::Point p = t(tip.x, tip.z), q = t(before.x, before.z);
  arrowhead(pen, p, p.x - q.x, p.y - q.y);
}

void hatch(const Pen& pen, const plot::Transform& t, const SchematicMark& m, double side) {
  const double y = t.to_y(m.a.z), x0 = t.to_x(std::min(m.a.x, m.b.x)), x1 = t.to_x(std::max(m.a.x, m.b.x));
  for (double x = x0 + kHatch; x <= x1; x += kHatch) pen.record({{x, y}, {x - kHatch, y + side * kHatch}});
  pen.record({{x0, y}, {x1, y}});
  if (!pen.cr) return;
  cairo_t* cr = pen.cr;
  cairo_new_path(cr);
  for (double x = x0 + kHatch; x <= x1; x += kHatch) {
    cairo_move_to(cr, x, y);
    cairo_line_to(cr, x - kHatch, y + side * kHatch);
  }
  plot::detail::set_line(cr, plot::LineStyle::Solid, kThin);
  cairo_stroke(cr);
  cairo_move_to(cr, x0, y);
  cairo_line_to(cr, x1, y);
  plot::detail::set_line(cr, plot::LineStyle::Solid, kBody);
  cairo_stroke(cr);
}

void circle(const Pen& pen, plot::Point c, double diameter, bool filled) {
  std::vector<plot::Point> ring;
  for (int k = 0; k < 16; ++k) {
    const double a = 2 * std::numbers::pi * k / 16;
    ring.push_back({c.x + diameter / 2 * std::cos(a), c.y + diameter / 2 * std::sin(a)});
  }
  pen.record(ring, true);
  if (!pen.cr) return;
  cairo_t* cr = pen.cr;
  cairo_new_path(cr);
  cairo_arc(cr, c.x, c.y, diameter / 2, 0, 2 * std::numbers::pi);
  plot::detail::set_color(cr, filled ? plot::palette::black : plot::palette::white);
  cairo_fill_preserve(cr);
  plot::detail::set_color(cr, plot::palette::black);
  plot::detail::set_line(cr, plot::LineStyle::Solid, kThin);
  cairo_stroke(cr);
}

double mass_diameter(double mass) { return 3.0 + 1.3 * std::sqrt(std::max(mass, 0.0)); }

void draw_mark(const Pen& pen, const plot::Transform& t, const SchematicMark& m) {
  cairo_t* cr = pen.cr;
  const plot::Point a = t(m.a.x, m.a.z), b = t(m.b.x, m.b.z);
  switch (m.mark) {
    case Mark::Link: stroke(pen, t, {m.a, m.b}, plot::LineStyle::Solid, kBody); break;
    case Mark::Virtual: stroke(pen, t, {m.a, m.b}, plot::LineStyle::Dashed, 0.9); break;
    case Mark::Guide: stroke(pen, t, {m.a, m.b}, plot::LineStyle::Dashed, kGuide, plot::palette::grey); break;
    case Mark::Arc: stroke(pen, t, arc_points(m.a, m.value, m.b.x, m.b.z), plot::LineStyle::Solid, kBody); break;
    case Mark::Mass: circle(pen, a, mass_diameter(m.value), true); break;
    case Mark::Joint: circle(pen, a, 3.2, false); break;
    case Mark::Centre: {
      circle(pen, a, 3.6, false);
      pen.record({{a.x - 1.8, a.y}, {a.x + 1.8, a.y}});
      pen.record({{a.x, a.y - 1.8}, {a.x, a.y + 1.8}});
      if (!cr) break;
      cairo_move_to(cr, a.x - 1.8, a.y);
      cairo_line_to(cr, a.x + 1.8, a.y);
      cairo_move_to(cr, a.x, a.y - 1.8);
      cairo_line_to(cr, a.x, a.y + 1.8);
      cairo_stroke(cr);
      break;
    }
    case Mark::Slider: {
      // A sleeve 6 pt wide around the segment a -> b.
      const double dx = b.x - a.x, dy = b.y - a.y, n = std::hypot(dx, dy), w = 3.0;
      const double nx = -dy / n * w, ny = dx / n * w;
      pen.record({{a.x + nx, a.y + ny}, {b.x + nx, b.y + ny}, {b.x - nx, b.y - ny}, {a.x - nx, a.y - ny}}, true);
      if (!cr) break;
      cairo_new_path(cr);
      cairo_move_to(cr, a.x + nx, a.y + ny);
      cairo_line_to(cr, b.x + nx, b.y + ny);
      cairo_line_to(cr, b.x - nx, b.y - ny);
      cairo_line_to(cr, a.x - nx, a.y - ny);
      cairo_close_path(cr);
      plot::detail::set_color(cr, plot::palette::white);
      cairo_fill_preserve(cr);
      plot::detail::set_color(cr, plot::palette::black);
      plot::detail::set_line(cr, plot::LineStyle::Solid, 0.8);
      cairo_stroke(cr);
      break;
    }
    case Mark::Ground: hatch(pen, t, m, 1.0); break;
    case Mark::Ceiling: hatch(pen, t, m, -1.0); break;
    case Mark::Dimension: {
      const Vec2 n = left_normal(m.a, m.b);
      const Vec2 a2{m.a.x + m.value * n.x, m.a.z + m.value * n.z}, b2{m.b.x + m.value * n.x, m.b.z + m.value * n.z};
      // Extension lines from the measured points to a little past the dimension line.
      const double past = 0.15 * std::abs(m.value) * (m.value < 0 ? -1 : 1);
      for (const auto& [from, to] : {std::pair{m.a, a2}, std::pair{m.b, b2}})
        stroke(pen, t, {from, {to.x + past * n.x, to.z + past * n.z}}, plot::LineStyle::Solid, 0.35,
               plot::palette::grey);
      stroke(pen, t, {a2, b2}, plot::LineStyle::Solid, kThin);
      arrow_end(pen, t, b2, a2);
      arrow_end(pen, t, a2, b2);
      break;
    }
    case Mark::Angle: {
      const std::vector<Vec2> pts = arc_points(m.a, m.value, m.b.x, m.b.z);
      stroke(pen, t, pts, plot::LineStyle::Solid, kThin);
      arrow_end(pen, t, pts[pts.size() - 2], pts.back());
      break;
    }
    case Mark::Arrow:
      stroke(pen, t, {m.a, m.b}, plot::LineStyle::Solid, 0.7);
      arrow_end(pen, t, m.a, m.b);
      break;
    case Mark::Label:
    case Mark::Title: break;
  }
}

// Where a mark's label goes: its anchor point and its natural compass place.
std::pair<Vec2, std::string> label_site(const SchematicMark& m) {
  switch (m.mark) {
    case Mark::Dimension: {
      const Vec2 n = left_normal(m.a, m.b);
      const double s = m.value < 0 ? -1.0 : 1.0;
      return {{(m.a.x + m.b.x) / 2 + m.value * n.x, (m.a.z + m.b.z) / 2 + m.value * n.z}, compass(s * n.x, s * n.z)};
    }
    case Mark::Angle: {
      const double mid = (m.b.x + m.b.z) / 2;
      const Vec2 d = direction(mid);
      return {on_circle(m.a, m.value, mid), compass(d.x, d.z)};
    }
    case Mark::Arrow: return {m.b, compass(m.b.x - m.a.x, m.b.z - m.a.z)};
    case Mark::Label: return {m.a, "c"};
    default: return {m.a, "ne"};
  }
}

plot::DataBox extent(const std::vector<const SchematicMark*>& marks) {
  plot::DataBox box{{1e300, -1e300}, {1e300, -1e300}};
  auto grow = [&](Vec2 v) {
    box.x = {std::min(box.x.lo, v.x), std::max(box.x.hi, v.x)};
    box.y = {std::min(box.y.lo, v.z), std::max(box.y.hi, v.z)};
  };
  for (const SchematicMark* m : marks) {
    switch (m->mark) {
      case Mark::Arc:
      case Mark::Angle:
        for (const Vec2& v : arc_points(m->a, m->value, m->b.x, m->b.z)) grow(v);
        break;
      case Mark::Mass:
      case Mark::Joint:
      case Mark::Centre:
      case Mark::Label: grow(m->a); break;
      case Mark::Title: break;
      default: grow(m->a), grow(m->b);
    }
  }
  return box;
}

}  // namespace

void schematic_render(const Spec& spec, const std::string& data_dir, const std::string& out_base) {
  const std::string path = dataset_path(data_dir, spec.id());
  const Schematic s = Schematic::from_dataset(io::read_csv(path, 1));
  const int panels = std::max(1, s.panels());
  plot::Figure fig = make_figure(spec, 1, panels, io::read_sidecar(path));
  fig.set_panel_labels(panels > 1 ? plot::PanelLabels::Caption : plot::PanelLabels::None);
  std::vector<std::vector<const SchematicMark*>> marks(panels);
  for (const SchematicMark& m : s.marks()) marks[m.panel].push_back(&m);
  // Every panel at one scale, so lengths compare across panels (Fig. 5's two models).
  std::vector<plot::DataBox> boxes;
  double width = 0, height = 0;
  for (const auto& in_panel : marks) {
    boxes.push_back(extent(in_panel));
    width = std::max(width, boxes.back().x.span());
    height = std::max(height, boxes.back().y.span());
  }
  const double grow = 1 + 2 * spec.number("plot.margin", 0.08);
  std::map<std::string, std::string> pins;  // label -> compass place, from plot.label_places
  if (spec.has("plot.label_places"))
    for (const std::string& e : spec.texts("plot.label_places")) {
      const auto at = e.rfind('@');
      const std::string place = at == std::string::npos ? "" : e.substr(at + 1);
      if (at == std::string::npos || (place != "c" && placement(place).anchor == plot::Anchor::Center))
        throw std::runtime_error(spec.path() + ": plot.label_places: '" + e +
                                 "' is not label@place (e, ne, n, nw, w, sw, s, se, c)");
      pins[e.substr(0, at)] = place;
    }
  for (int p = 0; p < panels; ++p) {
    plot::Axes& ax = fig.add_panel(0, p);
    ax.set_equal_aspect(true).set_frame(plot::Frame::None).show_xaxis(false).show_yaxis(false);
    const double cx = (boxes[p].x.lo + boxes[p].x.hi) / 2, cz = (boxes[p].y.lo + boxes[p].y.hi) / 2;
    ax.set_xlim(cx - grow * width / 2, cx + grow * width / 2).set_ylim(cz - grow * height / 2, cz + grow * height / 2);
    ax.custom(
        [in_panel = marks[p]](cairo_t* cr, const plot::Transform& t) {
          for (const SchematicMark* m : in_panel) draw_mark({cr, nullptr}, t, *m);
        },
        std::nullopt,
        [in_panel = marks[p]](const plot::Transform& t) {
          std::vector<plot::Segment> lines;
          for (const SchematicMark* m : in_panel) draw_mark({nullptr, &lines}, t, *m);
          return lines;
        });
    for (const SchematicMark* m : marks[p]) {
      if (m->label.empty()) continue;
      if (m->mark == Mark::Title) {
        ax.set_caption(m->label);
        continue;
      }
      auto [at, natural] = label_site(*m);
      // The spec's pin, else the dataset's place, else the mark's natural one; only a pinned
      // label stays put, the others move clear of the drawn lines.
      const auto pin = pins.find(m->label);
      const bool pinned = pin != pins.end();
      Placement place = placement(pinned ? pin->second : m->place.empty() ? natural : m->place);
      double gap = kGap;
      if (m->mark == Mark::Mass) {
        const double r = mass_diameter(m->value) / 2;
        gap += r;
        place.offset.x += place.offset.x > 0 ? r : place.offset.x < 0 ? -r : 0;
        place.offset.y += place.offset.y > 0 ? r : place.offset.y < 0 ? -r : 0;
      }
      ax.text(at.x, at.z, m->label, {.anchor = place.anchor, .offset = place.offset, .avoid = !pinned, .gap = gap});
    }
  }
  save_all(fig, out_base);
}

}  // namespace kneewalk::figures
