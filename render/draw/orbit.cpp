// Beyond the paper: orbit diagrams (orbit_am, orbit_delta), one panel per foot radius. Grey dots:
// θ̇1 after each recorded heel strike of the continued walk; lines: the Newton branches, period 1
// in blue (dashed where unstable), period 2 in vermillion (each of its two points), period 4 in
// green; dotted verticals: the flips; the outcome that ends the walk written where it ends.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>
#include <nlohmann/json.hpp>

#include "draw/figure_render.hpp"

namespace kneewalk::figures {

namespace {

std::string axis_label(const std::string& param) {
  return param == "Am" ? "Amplitude <i>A</i><sub>m</sub> [rad]" : "Delay δ [s]";
}

// Splits a branch into runs of equal stability so that each run is one line.
void plot_branch(plot::Axes& ax, const std::vector<double>& x, const std::vector<double>& y,
                 const std::vector<bool>& stable, plot::Color color, const std::string& label) {
  std::size_t i = 0;
  bool labelled = false;
  while (i < x.size()) {
    std::size_t j = i;
    while (j + 1 < x.size() && stable[j + 1] == stable[i]) ++j;
    // Runs share their end point, so that the line is unbroken across a change of stability.
    const std::size_t end = std::min(j + 2, x.size());
    std::vector<double> xs(x.begin() + i, x.begin() + end), ys(y.begin() + i, y.begin() + end);
    ax.plot(xs, ys,
            {.color = color,
             .width = 1.0,
             .line = stable[i] ? plot::LineStyle::Solid : plot::LineStyle::Dashed,
             .label = !labelled && stable[i] ? label : std::string()});
    labelled = labelled || stable[i];
    i = j + 1;
  }
}

}  // namespace

void orbit_render(const Spec& spec, const std::string& data_dir, const std::string& out_base) {
  const std::string path = dataset_path(data_dir, spec.id());
  const io::Dataset d = io::read_csv(path, 1);
  const io::Dataset br = io::read_csv(dataset_path(data_dir, spec.id(), "_branches"));
  const nlohmann::json side = io::read_sidecar(path);
  const std::string xname = side.at("study").get<std::string>();
  const auto radii = side.at("radii").get<std::vector<double>>();
  plot::Figure fig = make_figure(spec, 1, static_cast<int>(radii.size()), side);
  const auto R = d.numbers("R"), x = d.numbers(xname), y = d.numbers("dth1");
  const auto bR = br.numbers("R"), bx = br.numbers(xname), by = br.numbers("dth1"), period = br.numbers("period"),
             point = br.numbers("point"), stable = br.numbers("stable");
  const plot::Color colors[] = {plot::palette::blue, plot::palette::vermillion, plot::palette::green,
                                plot::palette::purple};
  for (std::size_t k = 0; k < radii.size(); ++k) {
    plot::Axes& ax = fig.add_panel(0, static_cast<int>(k));
    std::vector<double> xs, ys;
    for (std::size_t i = 0; i < d.rows(); ++i)
      if (std::abs(R[i] - radii[k]) < 1e-9 && std::isfinite(y[i])) xs.push_back(x[i]), ys.push_back(y[i]);
    ax.scatter(xs, ys,
               {.color = plot::palette::grey,
                .line = plot::LineStyle::None,
                .marker = plot::Marker::Circle,
                .marker_size = 1.2,
                .label = k == 0 ? "walk" : ""});
    // Branch lines: one per (period, point of the orbit).
    std::map<std::pair<int, int>, std::tuple<std::vector<double>, std::vector<double>, std::vector<bool>>> lines;
    for (std::size_t i = 0; i < br.rows(); ++i) {
      if (std::abs(bR[i] - radii[k]) > 1e-9) continue;
      auto& [lx, ly, ls] = lines[{static_cast<int>(period[i]), static_cast<int>(point[i])}];
      lx.push_back(bx[i]), ly.push_back(by[i]), ls.push_back(stable[i] > 0.5);
    }
    for (const auto& [key, l] : lines) {
      const int level = static_cast<int>(std::lround(std::log2(key.first)));
      char label[32];
      std::snprintf(label, sizeof label, "period %d", key.first);
      plot_branch(ax, std::get<0>(l), std::get<1>(l), std::get<2>(l), colors[std::min(level, 3)],
                  k == 0 && key.second == 0 ? std::string(label) : std::string());
    }
    const nlohmann::json& info = side.at("per_radius").at(k);
    for (const auto& f : info.at("flips"))
      ax.axvline(f.at("value").get<double>(),
                 {.color = plot::palette::black, .width = 0.5, .line = plot::LineStyle::Dotted});
    ax.set_xlim(side.at("from").get<double>(), side.at("to").get<double>());
    char title[48];
    std::snprintf(title, sizeof title, "<i>R</i> = %.2f m", radii[k]);
    ax.set_title(title);
    ax.set_xlabel(axis_label(xname));
    if (k == 0) ax.set_ylabel("θ̇<sub>1</sub> after heel strike [rad/s]");
    // Where the walk ends on either side, and why.
    for (const char* side_name : {"lower", "upper"}) {
      if (!info.contains(side_name) || info.at(side_name).at("first_failing").is_null()) continue;
      const nlohmann::json& e = info.at(side_name);
      ax.axvline(e.at("first_failing").get<double>(),
                 {.color = plot::palette::grey, .width = 0.5, .line = plot::LineStyle::DashDot});
      // The lower end's outcome at the bottom right of its line, the upper end's at the top left
      // of its line: the two never meet.
      const bool lower = std::string(side_name) == "lower";
      const double y_at = ys.empty() ? 0.0
                          : lower    ? *std::min_element(ys.begin(), ys.end())
                                     : *std::max_element(ys.begin(), ys.end());
      ax.text(e.at("first_failing").get<double>(), y_at, e.at("why").get<std::string>(),
              {.size = 5.5,
               .color = plot::palette::grey,
               .anchor = lower ? plot::Anchor::BottomLeft : plot::Anchor::TopRight,
               .offset = {lower ? 2.0 : -2.0, 0.0}});
    }
    if (k == 0) ax.legend(legend_loc(spec));
  }
  save_all(fig, out_base);
}

}  // namespace kneewalk::figures
