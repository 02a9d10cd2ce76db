// Layout, styles and what the artists put on the page.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "plot/figure.hpp"
#include "test_util.hpp"

namespace kneewalk::plot {
namespace {

using testing::Pixels;
using testing::to_pixels;

Figure busy_figure() {
  Figure fig(PhysicalSize::mm(180, 120), 2, 3);
  const std::vector<double> x = {0, 1, 2, 3}, y = {-12345.5, 3, 7, 99999};
  Axes& a = fig.add_panel(0, 0);
  a.plot(x, y);
  a.set_xlabel("<i>t</i> [s]").set_ylabel("θ₁ [rad]").set_title("Title");
  Axes& b = fig.add_panel(0, 1, 1, 2);  // spans two columns
  b.plot(x, x);
  b.set_xlabel("x").set_ylabel("y");
  for (int col = 0; col < 3; ++col) {
    Axes& c = fig.add_panel(1, col);
    c.scatter(x, std::vector<double>{0.001, 0.002, 0.003, 0.004 * (col + 1)});
    c.set_xlabel("μ").set_ylabel("<i>u</i><sub>K</sub>");
  }
  return fig;
}

TEST(Layout, PanelsInsideFigureAndDisjoint) {
  const Figure fig = busy_figure();
  const std::vector<PanelLayout> l = fig.layout();
  ASSERT_EQ(l.size(), 5u);
  const Rect page{0, 0, fig.size().width_pt, fig.size().height_pt};
  for (std::size_t i = 0; i < l.size(); ++i) {
    EXPECT_TRUE(page.contains(l[i].cell)) << i;
    EXPECT_TRUE(l[i].cell.contains(l[i].plot)) << i;
    EXPECT_GT(l[i].plot.w, 0.3 * l[i].cell.w) << i;
    EXPECT_GT(l[i].plot.h, 0.3 * l[i].cell.h) << i;
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_FALSE(l[i].cell.overlaps(l[j].cell)) << i << " " << j;
      EXPECT_FALSE(l[i].plot.overlaps(l[j].plot)) << i << " " << j;
    }
  }
  // The spanning panel is about twice as wide as a single one.
  EXPECT_GT(l[1].cell.w, 1.9 * l[0].cell.w);
}

TEST(Layout, FramesAlignAcrossPanels) {
  const std::vector<PanelLayout> l = busy_figure().layout();
  // Same column: same left edge although the y tick labels differ in width.
  EXPECT_DOUBLE_EQ(l[0].plot.x, l[2].plot.x);
  // Same row: same top and bottom.
  EXPECT_DOUBLE_EQ(l[2].plot.y, l[3].plot.y);
  EXPECT_DOUBLE_EQ(l[2].plot.bottom(), l[4].plot.bottom());
  EXPECT_DOUBLE_EQ(l[0].plot.bottom(), l[1].plot.bottom());
}

TEST(Layout, WideTickLabelsTakeRoom) {
  Figure narrow(PhysicalSize::mm(80, 60));
  narrow.add_panel(0, 0).plot(std::vector<double>{0, 1}, std::vector<double>{0, 1});
  Figure wide(PhysicalSize::mm(80, 60));
  wide.add_panel(0, 0).plot(std::vector<double>{0, 1}, std::vector<double>{-12345.5, 12345.5});
  EXPECT_GT(wide.layout()[0].plot.x, narrow.layout()[0].plot.x + 5);
}

TEST(Layout, TicksInsideLimitsAndSpacedForLabels) {
  for (double width_mm : {40.0, 80.0, 170.0}) {
    Figure fig(PhysicalSize::mm(width_mm, 50));
    Axes& ax = fig.add_panel(0, 0);
    ax.plot(std::vector<double>{0, 1}, std::vector<double>{0, 1});
    ax.set_xlim(-12345, 23456);
    const PanelLayout l = fig.layout()[0];
    ASSERT_GE(l.xticks.size(), 2u) << width_mm;
    EXPECT_GE(l.xticks.front(), -12345);
    EXPECT_LE(l.xticks.back(), 23456);
    // Six-character labels at 7 pt need some 25 pt; never denser than that.
    EXPECT_GT((l.xticks[1] - l.xticks[0]) * l.transform.scale_x(), 25.0) << width_mm;
  }
}

TEST(Layout, AutoLimitsContainDataWithMargin) {
  Figure fig(PhysicalSize::mm(80, 60));
  Axes& ax = fig.add_panel(0, 0);
  ax.plot(std::vector<double>{2, 4}, std::vector<double>{-1, 3});
  const Transform t = fig.layout()[0].transform;
  EXPECT_NEAR(t.xlim().lo, 2 - 0.1, 1e-12);
  EXPECT_NEAR(t.xlim().hi, 4 + 0.1, 1e-12);
  EXPECT_NEAR(t.ylim().lo, -1 - 0.2, 1e-12);
  EXPECT_NEAR(t.ylim().hi, 3 + 0.2, 1e-12);
}

TEST(Layout, ImagesSetTightLimits) {
  Figure fig(PhysicalSize::mm(80, 60));
  Axes& ax = fig.add_panel(0, 0);
  ax.image({1, 1, 3, {255, 0, 0}}, {-1, 1}, {0, 5});
  const Transform t = fig.layout()[0].transform;
  EXPECT_DOUBLE_EQ(t.xlim().lo, -1);
  EXPECT_DOUBLE_EQ(t.ylim().hi, 5);
}

TEST(Layout, EqualAspectGivesEqualScales) {
  Figure fig(PhysicalSize::mm(120, 50));
  Axes& ax = fig.add_panel(0, 0);
  ax.plot(std::vector<double>{0, 1}, std::vector<double>{0, 1});
  ax.set_equal_aspect(true, Anchor::Bottom);
  const Transform t = fig.layout()[0].transform;
  EXPECT_NEAR(t.scale_x(), t.scale_y(), 1e-9 * t.scale_x());
  EXPECT_NEAR(t.ylim().lo, -0.05, 1e-12);  // Bottom: the lower limit stays
  EXPECT_GT(t.xlim().span(), 1.5);         // the wide panel shows more x
}

TEST(Layout, PanelErrors) {
  Figure fig(PhysicalSize::mm(80, 60), 2, 2);
  fig.add_panel(0, 0, 1, 2);
  EXPECT_THROW(fig.add_panel(0, 1), std::invalid_argument);
  EXPECT_THROW(fig.add_panel(2, 0), std::out_of_range);
  EXPECT_THROW(fig.add_panel(1, 1, 1, 2), std::out_of_range);
  EXPECT_NO_THROW(fig.add_panel(1, 1));
  EXPECT_THROW(fig.set_width_ratios({1}), std::invalid_argument);
  EXPECT_THROW(Figure(PhysicalSize::mm(0, 10)), std::invalid_argument);
}

TEST(Layout, TooSmallFigureIsAnError) {
  Figure fig(PhysicalSize::mm(10, 8));
  fig.add_panel(0, 0).set_xlabel("a long axis label").set_ylabel("another");
  EXPECT_THROW(fig.layout(), std::runtime_error);
}

TEST(Layout, CaptionsTakeRoomBelow) {
  Figure corner(PhysicalSize::mm(80, 60));
  corner.add_panel(0, 0).set_caption("Energy over one step, with a caption long enough to wrap onto two lines");
  Figure caption(PhysicalSize::mm(80, 60));
  caption.set_panel_labels(PanelLabels::Caption);
  caption.add_panel(0, 0).set_caption("Energy over one step, with a caption long enough to wrap onto two lines");
  EXPECT_LT(caption.layout()[0].plot.bottom(), corner.layout()[0].plot.bottom() - 15);
}

TEST(Styles, DashArraysDifferPerStyle) {
  EXPECT_TRUE(dash_pattern(LineStyle::Solid, 1).empty());
  EXPECT_TRUE(dash_pattern(LineStyle::None, 1).empty());
  const auto dashed = dash_pattern(LineStyle::Dashed, 1);
  const auto dashdot = dash_pattern(LineStyle::DashDot, 1);
  const auto dotted = dash_pattern(LineStyle::Dotted, 1);
  EXPECT_EQ(dashed.size(), 2u);
  EXPECT_EQ(dashdot.size(), 4u);
  EXPECT_EQ(dotted.size(), 2u);
  EXPECT_NE(dashed, dotted);
  EXPECT_EQ(dotted[0], 0.0);  // dots: zero-length dashes with round caps
  // Lengths follow the line width.
  EXPECT_DOUBLE_EQ(dash_pattern(LineStyle::Dashed, 2)[0], 2 * dashed[0]);
}

TEST(Styles, InvalidInputIsRejectedEarly) {
  Figure fig(PhysicalSize::mm(80, 60));
  Axes& ax = fig.add_panel(0, 0);
  EXPECT_THROW(ax.set_xlabel("<b>unclosed"), std::invalid_argument);
  EXPECT_THROW(ax.plot(std::vector<double>{1, 2}, std::vector<double>{1}), std::invalid_argument);
  EXPECT_THROW(ax.set_xlim(1, 1), std::invalid_argument);
  EXPECT_THROW(ax.image({2, 2, 3, {1, 2, 3}}, {0, 1}, {0, 1}), std::invalid_argument);
}

// One long horizontal line per style, through the middle of an empty panel.
Pixels line_image(LineStyle style, double& row) {
  Figure fig(PhysicalSize::mm(60, 20));
  fig.set_dpi(200).set_panel_labels(PanelLabels::None);
  Axes& ax = fig.add_panel(0, 0);
  ax.plot(std::vector<double>{0, 1}, std::vector<double>{0.5, 0.5},
          {.color = palette::black, .width = 1.5, .line = style});
  ax.set_xlim(0, 1).set_ylim(0, 1).set_frame(Frame::None).show_xaxis(false).show_yaxis(false);
  row = to_pixels(fig, {0, fig.layout()[0].transform.to_y(0.5)}).y;
  return Pixels(fig.render(Format::Png));
}

// Lengths [px] of the inked runs along the line, without the partial ones at the ends.
std::vector<int> ink_runs(LineStyle style) {
  double row = 0;
  const Pixels p = line_image(style, row);
  std::vector<int> runs;
  int run = 0;
  for (int x = p.width() / 6; x < 5 * p.width() / 6; ++x) {
    if (p.at(x, static_cast<int>(row)).darkness() > 300) {
      ++run;
    } else if (run > 0) {
      runs.push_back(run);
      run = 0;
    }
  }
  if (run > 0) runs.push_back(run);
  if (runs.size() > 2) runs = std::vector<int>(runs.begin() + 1, runs.end() - 1);
  return runs;
}

TEST(Styles, LineStylesRenderDifferently) {
  const std::vector<int> solid = ink_runs(LineStyle::Solid);
  const std::vector<int> dashed = ink_runs(LineStyle::Dashed);
  const std::vector<int> dashdot = ink_runs(LineStyle::DashDot);
  const std::vector<int> dotted = ink_runs(LineStyle::Dotted);
  EXPECT_EQ(solid.size(), 1u);
  ASSERT_GE(dashed.size(), 5u);
  ASSERT_GE(dashdot.size(), 4u);
  ASSERT_GE(dotted.size(), 5u);
  const auto [dmin, dmax] = std::minmax_element(dashed.begin(), dashed.end());
  EXPECT_LE(*dmax - *dmin, 2);  // dashes of one length
  const auto [ddmin, ddmax] = std::minmax_element(dashdot.begin(), dashdot.end());
  EXPECT_GT(*ddmax, 3 * *ddmin);                                      // long dashes and short dots alternate
  EXPECT_LT(*std::max_element(dotted.begin(), dotted.end()), *dmin);  // dots shorter than dashes
  EXPECT_GT(dotted.size(), dashed.size());
}

TEST(Styles, FilledAndOpenMarkers) {
  Figure fig(PhysicalSize::mm(40, 30));
  fig.set_dpi(200).set_panel_labels(PanelLabels::None);
  Axes& ax = fig.add_panel(0, 0);
  ax.set_xlim(0, 3).set_ylim(0, 1);
  const Marker shapes[] = {Marker::Circle, Marker::Square, Marker::Diamond};
  for (int i = 0; i < 3; ++i) {
    ax.scatter(std::vector<double>{i + 0.5}, std::vector<double>{0.3},
               {.color = palette::black, .marker = shapes[i], .marker_size = 8, .marker_filled = true});
    ax.scatter(std::vector<double>{i + 0.5}, std::vector<double>{0.7},
               {.color = palette::black, .marker = shapes[i], .marker_size = 8, .marker_filled = false});
  }
  const Pixels p(fig.render(Format::Png));
  const Transform t = fig.layout()[0].transform;
  for (int i = 0; i < 3; ++i) {
    const Point filled = to_pixels(fig, t(i + 0.5, 0.3));
    const Point open = to_pixels(fig, t(i + 0.5, 0.7));
    EXPECT_GT(p.at(filled.x, filled.y).darkness(), 600) << i;
    EXPECT_LT(p.at(open.x, open.y).darkness(), 30) << i;  // hollow centre
    // The open marker's outline, 4 pt (about 11 px) left of its centre, or nearly.
    int outline = 0;
    for (int dx = 6; dx <= 16; ++dx) outline = std::max(outline, p.at(open.x - dx, open.y).darkness());
    EXPECT_GT(outline, 300) << i;
  }
}

TEST(Artists, RasterIsNearestNeighbour) {
  Figure fig(PhysicalSize::mm(50, 50));
  fig.set_dpi(150).set_panel_labels(PanelLabels::None);
  Axes& ax = fig.add_panel(0, 0);
  // Row 0 on top: red, green / blue, white.
  ax.image({2, 2, 3, {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255}}, {0, 2}, {0, 2});
  const Pixels p(fig.render(Format::Png));
  const Transform t = fig.layout()[0].transform;
  auto colour = [&](double x, double y) {
    const Point q = to_pixels(fig, t(x, y));
    return p.at(static_cast<int>(q.x), static_cast<int>(q.y));
  };
  EXPECT_EQ(colour(0.5, 1.5), (testing::Rgb{255, 0, 0}));
  EXPECT_EQ(colour(1.5, 1.5), (testing::Rgb{0, 255, 0}));
  EXPECT_EQ(colour(0.5, 0.5), (testing::Rgb{0, 0, 255}));
  // Right next to the cell boundary, still a pure colour: no smoothing.
  EXPECT_EQ(colour(0.97, 1.5), (testing::Rgb{255, 0, 0}));
  EXPECT_EQ(colour(1.03, 1.5), (testing::Rgb{0, 255, 0}));
}

TEST(Artists, RasterRowOrderCanStartAtTheBottom) {
  Figure fig(PhysicalSize::mm(40, 40));
  fig.set_dpi(100).set_panel_labels(PanelLabels::None);
  Axes& ax = fig.add_panel(0, 0);
  ax.image({1, 2, 3, {255, 0, 0, 0, 0, 255}, false}, {0, 1}, {0, 2});  // row 0 (red) at the bottom
  const Pixels p(fig.render(Format::Png));
  const Point q = to_pixels(fig, fig.layout()[0].transform(0.5, 0.5));
  EXPECT_EQ(p.at(q.x, q.y), (testing::Rgb{255, 0, 0}));
}

// Ink bounding-box height of one text in an otherwise empty panel [px].
int ink_height(const std::string& markup) {
  Figure fig(PhysicalSize::mm(30, 20));
  fig.set_dpi(300).set_panel_labels(PanelLabels::None);
  Axes& ax = fig.add_panel(0, 0);
  ax.set_xlim(0, 1).set_ylim(0, 1).set_frame(Frame::None).show_xaxis(false).show_yaxis(false);
  ax.text(0.5, 0.5, markup, {.size = 10});
  const Pixels p(fig.render(Format::Png));
  int top = p.height(), bottom = -1;
  for (int y = 0; y < p.height(); ++y)
    for (int x = 0; x < p.width(); ++x)
      if (p.at(x, y).darkness() > 200) {
        top = std::min(top, y);
        bottom = std::max(bottom, y);
      }
  return bottom - top;
}

// Pango 1.50 draws <sub> several times too large under a scaled cairo_t (as PNG
// output uses); the markup is rewritten to avoid that.
TEST(Artists, SubscriptsAreSmallInPng) {
  const int plain = ink_height("K");
  const int sub = ink_height("<sub>K</sub>");
  ASSERT_GT(plain, 20);
  EXPECT_LT(sub, 0.8 * plain);
  EXPECT_GT(sub, 0.5 * plain);
}

TEST(Artists, CustomCallbackDrawsInDataCoordinates) {
  Figure fig(PhysicalSize::mm(40, 40));
  fig.set_dpi(100).set_panel_labels(PanelLabels::None);
  Axes& ax = fig.add_panel(0, 0);
  ax.custom(
      [](cairo_t* cr, const Transform& t) {
        const Point c = t(3, 4);
        cairo_rectangle(cr, c.x - 3, c.y - 3, 6, 6);
        cairo_fill(cr);
      },
      DataBox{{0, 10}, {0, 10}});
  const PanelLayout l = fig.layout()[0];
  EXPECT_LE(l.transform.xlim().lo, 0);
  EXPECT_GE(l.transform.xlim().hi, 10);
  const Pixels p(fig.render(Format::Png));
  const Point hit = to_pixels(fig, l.transform(3, 4));
  const Point miss = to_pixels(fig, l.transform(7, 7));
  EXPECT_GT(p.at(hit.x, hit.y).darkness(), 700);
  EXPECT_LT(p.at(miss.x, miss.y).darkness(), 10);
}

}  // namespace
}  // namespace kneewalk::plot
