// Placement clear of the data: legends (LegendLoc::Best, outside when nothing inside is free)
// and labels that avoid the drawn lines, read from the figure's own geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "plot/figure.hpp"

namespace kneewalk::plot {
namespace {

int samples_in(const PanelGeometry& g, const Rect& box) {
  int n = 0;
  for (const Point& p : g.samples) n += inside(p, box);
  return n;
}

int lines_across(const PanelGeometry& g, const Rect& box) {
  int n = 0;
  for (const Segment& s : g.lines) n += crosses(s, box);
  return n;
}

std::vector<double> range(double lo, double hi, int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(lo + (hi - lo) * i / (n - 1));
  return v;
}

TEST(Placement, BestLegendLeavesTheCornerTheDataFill) {
  // A line along the top of the panel from left to right: both upper corners are taken.
  Figure fig(PhysicalSize::mm(80, 60));
  Axes& ax = fig.add_panel(0, 0);
  const std::vector<double> x = range(0, 1, 200);
  std::vector<double> y;
  for (double v : x) y.push_back(0.9 + 0.05 * std::sin(20 * v));
  ax.plot(x, y, {.label = "a curve"});
  ax.set_ylim(0, 1).legend();
  const PanelGeometry g = fig.geometry().at(0);
  ASSERT_TRUE(g.legend);
  EXPECT_EQ(samples_in(g, *g.legend), 0);
  EXPECT_EQ(lines_across(g, *g.legend), 0);
  EXPECT_GT(g.legend->y, g.plot.y + g.plot.h / 3) << "the legend should have left the top";
  EXPECT_TRUE(g.plot.contains(*g.legend));
}

TEST(Placement, PinnedLegendStaysWhereItIsPut) {
  Figure fig(PhysicalSize::mm(80, 60));
  Axes& ax = fig.add_panel(0, 0);
  const std::vector<double> x = range(0, 1, 50), y(50, 0.95);
  ax.plot(x, y, {.label = "a curve"});
  ax.set_ylim(0, 1).legend(LegendLoc::UpperRight);
  const PanelGeometry g = fig.geometry().at(0);
  ASSERT_TRUE(g.legend);
  EXPECT_LT(g.legend->y, g.plot.y + 10);
  EXPECT_GT(lines_across(g, *g.legend), 0);  // on the curve, as asked
}

TEST(Placement, LegendMovesOutsideWhenNoPlaceInsideIsFree) {
  // Markers on a fine grid over the whole panel: no inside place is free.
  auto make = [](LegendLoc loc) {
    Figure fig(PhysicalSize::mm(80, 60));
    Axes& ax = fig.add_panel(0, 0);
    std::vector<double> x, y;
    for (double a : range(0, 1, 25))
      for (double b : range(0, 1, 25)) x.push_back(a), y.push_back(b);
    ax.scatter(x, y, {.marker_size = 2.0, .label = "everywhere"});
    ax.legend(loc);
    return fig.geometry().at(0);
  };
  const PanelGeometry best = make(LegendLoc::Best), pinned = make(LegendLoc::UpperLeft);
  ASSERT_TRUE(best.legend);
  EXPECT_GE(best.legend->x, best.plot.right()) << "not outside";
  EXPECT_EQ(samples_in(best, *best.legend), 0);
  EXPECT_LT(best.plot.w, pinned.plot.w - best.legend->w) << "the plotting area did not narrow to make room";
}

TEST(Placement, AvoidingLabelLeavesTheLineItWouldSitOn) {
  Figure fig(PhysicalSize::mm(80, 60));
  Axes& ax = fig.add_panel(0, 0);
  // A vertical line through x = 0.5 and a label asked to sit on it (centred at its point).
  ax.plot(std::vector<double>{0.5, 0.5}, std::vector<double>{0, 1});
  ax.text(0.5, 0.5, "avoiding", {.anchor = Anchor::Center, .avoid = true});
  ax.text(0.5, 0.2, "pinned", {.anchor = Anchor::Center});
  ax.set_xlim(0, 1).set_ylim(0, 1);
  const PanelGeometry g = fig.geometry().at(0);
  ASSERT_EQ(g.labels.size(), 2u);
  EXPECT_EQ(g.label_text[0], "avoiding");
  EXPECT_EQ(lines_across(g, g.labels[0]), 0);
  EXPECT_GT(lines_across(g, g.labels[1]), 0);  // a pinned label is not moved
  // It moved only as far as it had to: beside the line, a gap away.
  const double cx = g.labels[0].x + g.labels[0].w / 2;
  EXPECT_LT(std::abs(cx - (g.plot.x + g.plot.w / 2)), g.labels[0].w / 2 + 4);
}

TEST(Placement, AvoidingLabelsDoNotOverlapEachOther) {
  Figure fig(PhysicalSize::mm(80, 60));
  Axes& ax = fig.add_panel(0, 0);
  for (int i = 0; i < 3; ++i) ax.text(0.5, 0.5, "same point", {.anchor = Anchor::Left, .avoid = true});
  ax.set_xlim(0, 1).set_ylim(0, 1);
  const PanelGeometry g = fig.geometry().at(0);
  ASSERT_EQ(g.labels.size(), 3u);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < i; ++j) EXPECT_FALSE(g.labels[i].overlaps(g.labels[j])) << i << " " << j;
}

TEST(Placement, GeometryMatchesWhatIsDrawnRepeatably) {
  Figure fig(PhysicalSize::mm(80, 60));
  Axes& ax = fig.add_panel(0, 0);
  ax.plot(range(0, 1, 10), range(0, 1, 10), {.label = "diagonal"});
  ax.legend();
  EXPECT_EQ(fig.render(Format::Pdf), fig.render(Format::Pdf));
  const PanelGeometry g = fig.geometry().at(0);
  EXPECT_EQ(g.samples.size(), 10u);
  EXPECT_EQ(g.lines.size(), 9u);
}

}  // namespace
}  // namespace kneewalk::plot
