#pragma once
// Coordinates used by the plotting library. Everything is laid out in points
// (1/72 inch) with y growing downwards, like Cairo; PNG output only scales the
// whole drawing by dpi/72, so a figure looks the same in every format.
#include <algorithm>
#include <optional>
#include <utility>

#include "geometry/interval.hpp"

namespace kneewalk::plot {

struct Point {
  double x = 0.0;
  double y = 0.0;
};

struct Rect {
  double x = 0.0;  // left [pt]
  double y = 0.0;  // top [pt]
  double w = 0.0;
  double h = 0.0;

  double right() const { return x + w; }
  double bottom() const { return y + h; }
  bool contains(const Rect& o) const { return o.x >= x && o.y >= y && o.right() <= right() && o.bottom() <= bottom(); }
  bool overlaps(const Rect& o) const { return o.x < right() && x < o.right() && o.y < bottom() && y < o.bottom(); }
};

// A straight piece of a drawn line [pt].
struct Segment {
  Point a, b;
};

// Liang-Barsky clipping: the parameter interval [t0, t1] ⊂ [0, 1] of the segment inside the
// closed rectangle, or (`interior`) through its open interior, where a piece merely touching an
// edge does not count; nullopt when there is none.
inline std::optional<std::pair<double, double>> clip_interval(const Segment& s, const Rect& r, bool interior) {
  double t0 = 0.0, t1 = 1.0;
  const double dx = s.b.x - s.a.x, dy = s.b.y - s.a.y;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {s.a.x - r.x, r.right() - s.a.x, s.a.y - r.y, r.bottom() - s.a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {  // parallel to this edge: outside it (or on it, for the interior) is out
      if (interior ? q[i] <= 0.0 : q[i] < 0.0) return std::nullopt;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0.0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
    if (interior ? t0 >= t1 : t0 > t1) return std::nullopt;
  }
  return std::pair{t0, t1};
}

// Whether the segment passes through the rectangle's interior.
inline bool crosses(const Segment& s, const Rect& r) { return clip_interval(s, r, true).has_value(); }

inline bool inside(const Point& p, const Rect& r) {
  return p.x > r.x && p.x < r.right() && p.y > r.y && p.y < r.bottom();
}

inline Rect inflated(const Rect& r, double by) { return {r.x - by, r.y - by, r.w + 2 * by, r.h + 2 * by}; }

// Where a text's bounding box is pinned to its position.
enum class Anchor { TopLeft, Top, TopRight, Left, Center, Right, BottomLeft, Bottom, BottomRight };

// The shift [pt, y down] that holds a text anchored at `a` `gap` points clear of its point, for
// TextStyle::offset: Anchor::Right (the text left of the point) moves it left, BottomLeft (the
// text above and right) moves it up and right, Center not at all.
constexpr Point anchor_gap(Anchor a, double gap) {
  switch (a) {
    case Anchor::Right: return {-gap, 0};
    case Anchor::Left: return {gap, 0};
    case Anchor::Top: return {0, gap};
    case Anchor::Bottom: return {0, -gap};
    case Anchor::TopLeft: return {gap, gap};
    case Anchor::TopRight: return {-gap, gap};
    case Anchor::BottomLeft: return {gap, -gap};
    case Anchor::BottomRight: return {-gap, -gap};
    case Anchor::Center: break;
  }
  return {};
}

// Data coordinates -> figure coordinates [pt] for one panel's plotting area.
// Custom draw callbacks get one, so stick diagrams and the like can place
// Cairo paths in data units while keeping line widths in points.
class Transform {
 public:
  Transform() = default;
  Transform(Rect area, Interval x, Interval y) : area_(area), x_(x), y_(y) {}

  Point operator()(double x, double y) const { return {to_x(x), to_y(y)}; }
  double to_x(double x) const { return area_.x + (x - x_.lo) * scale_x(); }
  double to_y(double y) const { return area_.bottom() - (y - y_.lo) * scale_y(); }
  // Points per data unit along each axis (both positive; y is flipped in to_y).
  double scale_x() const { return area_.w / x_.span(); }
  double scale_y() const { return area_.h / y_.span(); }

  const Rect& area() const { return area_; }
  const Interval& xlim() const { return x_; }
  const Interval& ylim() const { return y_; }

 private:
  Rect area_{0, 0, 1, 1};
  Interval x_;
  Interval y_;
};

}  // namespace kneewalk::plot
