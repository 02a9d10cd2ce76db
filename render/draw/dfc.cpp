// Beyond the paper: delayed feedback control of the gait. dfc_region: the spectral radius of the
// controlled period-1 orbit over (A_m, K), shaded where it is below 1 (darker: faster
// convergence, from ρ = 0.6 to 1), white where the orbit is unstable, grey where there is no period-1 gait.
// dfc_compare: the controlled and the uncontrolled walk from the same start beyond the flip.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "draw/figure_render.hpp"

namespace kneewalk::figures {

void dfc_region_render(const Spec& spec, const std::string& data_dir, const std::string& out_base) {
  const std::string path = dataset_path(data_dir, spec.id());
  const io::Dataset d = io::read_csv(path, 1);
  const nlohmann::json side = io::read_sidecar(path);
  const auto am = d.numbers("Am"), K = d.numbers("K"), rho = d.numbers("rho");
  const int nk = side.at("K_samples").get<int>();
  const int na = static_cast<int>(d.rows()) / nk;
  if (na < 2 || na * nk != static_cast<int>(d.rows())) throw std::runtime_error(path + ": not an (A_m, K) grid");
  plot::Raster img{.width = na, .height = nk, .channels = 3, .pixels = {}, .top_row_first = false};
  img.pixels.resize(static_cast<std::size_t>(na) * nk * 3);
  for (int a = 0; a < na; ++a)
    for (int k = 0; k < nk; ++k) {
      const double r = rho[static_cast<std::size_t>(a) * nk + k];
      std::uint8_t c[3] = {255, 255, 255};
      if (!std::isfinite(r)) {
        c[0] = c[1] = c[2] = 190;
      } else if (r < 1.0) {
        // Dark blue at ρ ≤ 0.6, pale blue at 1: the region's radii lie between 0.7 and 1.
        const double t = std::clamp((r - 0.6) / 0.4, 0.0, 1.0);
        c[0] = static_cast<std::uint8_t>(20 + 180 * t);
        c[1] = static_cast<std::uint8_t>(60 + 160 * t);
        c[2] = static_cast<std::uint8_t>(140 + 110 * t);
      }
      std::copy(c, c + 3, img.pixels.begin() + (static_cast<std::size_t>(k) * na + a) * 3);
    }
  const double da = (am[nk] - am[0]) / 2, dk = (K[1] - K[0]) / 2;
  plot::Figure fig = make_figure(spec, 1, 1, side);
  fig.set_panel_labels(plot::PanelLabels::None);
  plot::Axes& ax = fig.add_panel(0, 0);
  ax.image(img, {am.front() - da, am.back() + da}, {K.front() - dk, K.back() + dk});
  ax.set_xlim(am.front() - da, am.back() + da).set_ylim(K.front() - dk, K.back() + dk);
  ax.axhline(0.0, {.color = plot::palette::black, .width = 0.5, .line = plot::LineStyle::Dotted});
  const double gain = side.at("gain").get<double>();
  ax.axhline(
      gain,
      {.color = plot::palette::vermillion, .width = 0.8, .line = plot::LineStyle::Dashed, .label = "followed gain"});
  if (side.at("stable_uncontrolled").is_object())
    ax.axvline(side.at("stable_uncontrolled").at("to").get<double>() + da,
               {.color = plot::palette::black,
                .width = 0.8,
                .line = plot::LineStyle::DashDot,
                .label = "end of the stable range without control"});
  ax.set_xlabel("Amplitude <i>A</i><sub>m</sub> [rad]");
  const std::string state = side.at("state").get<std::string>();
  const std::string x = state == "th1" ? "θ<sub>1</sub>" : state == "dth1" ? "θ̇<sub>1</sub>" : "θ̇<sub>2</sub>";
  ax.set_ylabel("Gain <i>K</i> on " + x + " [rad per unit]");
  ax.legend(legend_loc(spec));
  save_all(fig, out_base);
}

void dfc_compare_render(const Spec& spec, const std::string& data_dir, const std::string& out_base) {
  const std::string path = dataset_path(data_dir, spec.id());
  const io::Dataset d = io::read_csv(path, 2);
  const nlohmann::json side = io::read_sidecar(path);
  const auto k = d.numbers("k");
  plot::Figure fig = make_figure(spec, 1, 3, side);
  const plot::SeriesStyle unc{.color = plot::palette::vermillion,
                              .line = plot::LineStyle::None,
                              .marker = plot::Marker::Circle,
                              .marker_size = 1.6,
                              .label = "uncontrolled"};
  const plot::SeriesStyle ctl{.color = plot::palette::blue,
                              .line = plot::LineStyle::None,
                              .marker = plot::Marker::Square,
                              .marker_size = 1.6,
                              .label = "controlled"};
  plot::Axes& a = fig.add_panel(0, 0);
  a.scatter(k, d.numbers("dth1_uncontrolled"), unc);
  a.scatter(k, d.numbers("dth1_controlled"), ctl);
  a.set_xlabel("Step <i>k</i>").set_ylabel("θ̇<sub>1</sub> after heel strike [rad/s]");
  a.legend(legend_loc(spec));
  plot::Axes& b = fig.add_panel(0, 1);
  auto log10_of = [](std::vector<double> v) {
    for (double& x : v) x = x > 0 ? std::log10(x) : NAN;
    return v;
  };
  plot::SeriesStyle u2 = unc, c2 = ctl;
  u2.label = c2.label = "";
  b.scatter(k, log10_of(d.numbers("error_uncontrolled")), u2);
  b.scatter(k, log10_of(d.numbers("error_controlled")), c2);
  b.set_xlabel("Step <i>k</i>").set_ylabel("log<sub>10</sub> |<i>s</i><sub>k</sub> − <i>s</i>*|<sub>∞</sub>");
  plot::Axes& c = fig.add_panel(0, 2);
  c.plot(k, d.numbers("Am_controlled"), {.color = plot::palette::blue, .width = 0.8});
  c.axhline(side.at("reference").at("Am").get<double>(),
            {.color = plot::palette::black, .width = 0.5, .line = plot::LineStyle::Dotted});
  c.set_xlabel("Step <i>k</i>").set_ylabel("Applied <i>A</i><sub>m,k</sub> [rad]");
  save_all(fig, out_base);
}

}  // namespace kneewalk::figures
