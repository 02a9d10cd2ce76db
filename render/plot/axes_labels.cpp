// Where text and annotation labels go. A label placed as given stays where its style puts it;
// one that avoids tries the compass places round its point, its own anchor first and then
// those nearest it, at one, two and three gaps, and takes the first whose box crosses no drawn
// line, no earlier label and not the plotting area's edge, or else the one crossing the
// fewest: labels added later give way to those added earlier.
#include <algorithm>
#include <limits>

#include "plot/axes_internal.hpp"

namespace kneewalk::plot {
namespace {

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

}  // namespace

namespace detail {

std::vector<std::optional<Rect>> place_labels(const std::vector<std::unique_ptr<Artist>>& artists, const Transform& t,
                                              const std::vector<Segment>& lines, const TextRenderer& text,
                                              const Theme& theme) {
  const Rect& area = t.area();
  std::vector<std::optional<Rect>> placed(artists.size());
  constexpr double kClear = 0.5;  // [pt] kept between a label and a line
  std::vector<Rect> labels;
  for (std::size_t i = 0; i < artists.size(); ++i) {
    const auto req = artists[i]->label(t);
    if (!req) continue;
    const TextSize size = text.measure(req->markup, label_font(theme, req->style));
    auto box_at = [&](Point at, Anchor an) {
      const Point off = anchor_offset(an, size);
      return Rect{at.x + off.x, at.y + off.y, size.w, size.h};
    };
    Rect best = box_at(req->at, req->style.anchor);
    if (req->style.avoid) {
      auto badness = [&](const Rect& box) {
        const Rect near = inflated(box, kClear);
        int bad = 0;
        for (const Segment& s : lines) bad += crosses(s, near);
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
    placed[i] = best;
    labels.push_back(best);
  }
  return placed;
}

}  // namespace detail
}  // namespace kneewalk::plot
