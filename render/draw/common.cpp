#include <span>
#include <stdexcept>
#include <nlohmann/json.hpp>

#include "draw/figure_render.hpp"

namespace kneewalk::figures {

plot::Figure make_figure(const Spec& spec, int rows, int cols, const nlohmann::json& sidecar) {
  const std::vector<double> size =
      spec.has("plot.size_mm") ? spec.numbers("plot.size_mm") : std::vector<double>{170, 120};
  if (size.size() != 2) throw std::runtime_error(spec.path() + ": plot.size_mm must hold two numbers");
  plot::Figure fig(plot::PhysicalSize::mm(size[0], size[1]), rows, cols);
  fig.set_dpi(spec.number("plot.dpi", 300));
  fig.set_metadata(plot::meta::figure_id, spec.id());
  nlohmann::json params = sidecar;
  params.erase("provenance");
  fig.set_metadata(plot::meta::parameters, params.dump());
  if (sidecar.contains("provenance"))
    fig.set_metadata(plot::meta::commit, sidecar["provenance"].value("commit", "unknown"));
  return fig;
}

namespace {
std::function<void(const std::string&, const plot::Figure&)> g_observer;
}

void set_figure_observer(std::function<void(const std::string&, const plot::Figure&)> observer) {
  g_observer = std::move(observer);
}

plot::LegendLoc legend_loc(const Spec& spec) {
  const std::string where = spec.text("plot.legend", "best");
  if (where == "upper-right") return plot::LegendLoc::UpperRight;
  if (where == "upper-left") return plot::LegendLoc::UpperLeft;
  if (where == "lower-right") return plot::LegendLoc::LowerRight;
  if (where == "lower-left") return plot::LegendLoc::LowerLeft;
  if (where == "outside") return plot::LegendLoc::Outside;
  return plot::LegendLoc::Best;
}

void save_all(const plot::Figure& fig, const std::string& out_base) {
  if (g_observer) g_observer(out_base, fig);
  // One set, the PNG (the Makefile's target) renamed last: never half a set of images.
  fig.save_together({out_base + ".pdf", out_base + ".svg", out_base + ".png"});
}

plot::LineStyle line_style(const Spec& spec, const std::string& name) {
  if (name == "solid") return plot::LineStyle::Solid;
  if (name == "dashed") return plot::LineStyle::Dashed;
  if (name == "dashdot") return plot::LineStyle::DashDot;
  if (name == "dotted") return plot::LineStyle::Dotted;
  throw std::runtime_error(spec.path() + ": unknown line style '" + name + "'");
}

void plot_by_step(plot::Axes& ax, const std::vector<double>& t, const std::vector<double>& y,
                  const std::vector<double>& step, plot::SeriesStyle style) {
  std::size_t begin = 0;
  for (std::size_t i = 1; i <= t.size(); ++i) {
    if (i < t.size() && step[i] == step[begin]) continue;
    ax.plot(std::span(t).subspan(begin, i - begin), std::span(y).subspan(begin, i - begin), style);
    style.label.clear();
    begin = i;
  }
}

}  // namespace kneewalk::figures
