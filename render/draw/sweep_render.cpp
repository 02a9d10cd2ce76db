// Figs. 12–14: parameter studies, one panel per descriptor in the spec's plot.y, in the paper's
// marker styles (open circles R = 0.45 m, squares 0.50 m, diamonds 0.55 m). Only convergent
// walking is drawn; a period-doubled value has one marker per branch at the same abscissa.
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <nlohmann/json.hpp>

#include "draw/figure_render.hpp"

namespace kneewalk::figures {

namespace {

std::string axis_label(const std::string& column) {
  if (column == "Am") return "Amplitude <i>A</i><sub>m</sub> [rad]";
  if (column == "delta") return "Delay δ [s]";
  if (column == "a2") return "Thigh length <i>a</i><sub>2</sub> [m]";
  if (column == "T") return "Step period <i>T</i> [s]";
  if (column == "V") return "Walking speed <i>V̄</i> [m/s]";
  if (column == "mu") return "Specific resistance μ";
  if (column == "clearance") return "Foot clearance [m]";
  return column;
}

void sweep_render(const Spec& spec, const std::string& data_dir, const std::string& out_base) {
  const std::string path = dataset_path(data_dir, spec.id());
  const io::Dataset d = io::read_csv(path, 1);
  const nlohmann::json side = io::read_sidecar(path);
  const std::string xname = side.at("study").get<std::string>();
  const std::vector<std::string> ys = spec.texts("plot.y");
  if (ys.empty()) throw std::runtime_error(spec.path() + ": plot.y needs at least one column");
  const std::vector<double> radii = side.at("radii").get<std::vector<double>>();

  const auto R = d.numbers("R"), x = d.numbers(xname);
  const auto outcome = d.strings("outcome");
  const plot::Marker markers[] = {plot::Marker::Circle, plot::Marker::Square, plot::Marker::Diamond};
  // The markers mean the same in every panel, so one legend serves them all, in the panel named.
  auto build = [&](std::size_t legend_panel) {
    plot::Figure fig = make_figure(spec, 1, static_cast<int>(ys.size()), side);
    if (ys.size() == 1) fig.set_panel_labels(plot::PanelLabels::None);
    for (std::size_t p = 0; p < ys.size(); ++p) {
      plot::Axes& ax = fig.add_panel(0, static_cast<int>(p));
      const auto y = d.numbers(ys[p]);
      for (std::size_t k = 0; k < radii.size(); ++k) {
        std::vector<double> xs, vs;
        for (std::size_t i = 0; i < d.rows(); ++i)
          if (std::abs(R[i] - radii[k]) < 1e-9 && outcome[i] == "walked" && std::isfinite(y[i])) {
            xs.push_back(x[i]);
            vs.push_back(y[i]);
          }
        char label[48];
        std::snprintf(label, sizeof label, "<i>R</i> = %.2f m", radii[k]);
        ax.scatter(xs, vs,
                   {.color = plot::palette::black,
                    .width = 0.6,
                    .line = plot::LineStyle::None,
                    .marker = markers[k % 3],
                    .marker_size = 3.2,
                    .marker_filled = false,
                    .label = p == legend_panel ? std::string(label) : std::string()});
      }
      ax.set_xlabel(axis_label(xname)).set_ylabel(axis_label(ys[p]));
      ax.set_xlim(side.at("from").get<double>(), side.at("to").get<double>());
      if (p == legend_panel) ax.legend(legend_loc(spec));
    }
    return fig;
  };
  // Placed by the rule (no pin in the spec): in the first panel with a free place inside, so
  // that no panel narrows for it; outside the last panel when none has one (its right is the
  // figure's edge, so no panel beside it narrows). A pin keeps it in the first panel.
  const bool by_rule = !spec.has("plot.legend") || spec.text("plot.legend") == "best";
  std::size_t legend_panel = by_rule ? ys.size() - 1 : 0;
  if (by_rule)
    for (std::size_t p = 0; p < ys.size(); ++p) {
      const plot::PanelGeometry g = build(p).geometry().at(p);
      if (g.legend && g.plot.contains(*g.legend)) {
        legend_panel = p;
        break;
      }
    }
  const plot::Figure fig = build(legend_panel);
  save_all(fig, out_base);
}

}  // namespace

void fig12_render(const Spec& s, const std::string& d, const std::string& o) { sweep_render(s, d, o); }
void fig13_render(const Spec& s, const std::string& d, const std::string& o) { sweep_render(s, d, o); }
void fig14_render(const Spec& s, const std::string& d, const std::string& o) { sweep_render(s, d, o); }

}  // namespace kneewalk::figures
